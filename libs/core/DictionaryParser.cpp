#include "core/Dictionary.hpp"
#include "core/DictionaryTokenizer.hpp"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace mps {

namespace {

// Deeper nesting than this is not a dictionary anybody writes; refusing it keeps the
// recursive reader (and the recursive destructor) off the end of the stack.
constexpr std::size_t maxNesting = 200;

// Macros copying macros grow exponentially (`b $a $a; c $b $b; ...`); a bound on what all
// expansions of one read may copy turns that into an error instead of a hang. Real
// dictionaries copy a few hundred tokens at most.
constexpr std::size_t maxMacroCopies = 100000;

// `#includeEtc "caseDicts/..."`: the file under the suite's etc folder, as OpenFOAM's
// #includeEtc finds its own: $MPS_PROJECT_DIR/etc (set by etc/bashrc), else the etc folder
// of the source tree the tools were built from.
fs::path etcFile(const fs::path& name, const SourcePosition& requestedAt)
{
    if (name.is_absolute()) {
        throw Error("#includeEtc takes a path inside the etc folder, not the absolute path '" +
                        name.string() + "' (use #include for that)",
                    requestedAt);
    }
    std::vector<fs::path> folders;
    if (const char* project = std::getenv("MPS_PROJECT_DIR"); project && *project) {
        folders.push_back(fs::path(project) / "etc");
    }
    folders.push_back(MPS_ETC_DIR);
    std::error_code ec;
    for (const auto& folder : folders) {
        if (fs::is_regular_file(folder / name, ec)) {
            return (folder / name).lexically_normal();
        }
    }
    std::string searched;
    for (const auto& folder : folders) {
        searched += (searched.empty() ? "" : ", ") + folder.string();
    }
    throw Error("#includeEtc: no file '" + name.string() + "' in " + searched, requestedAt);
}

bool isPunctuation(const Token& token, const char* text)
{
    return token.kind == Token::Kind::punctuation && token.text == text;
}

bool isMacro(const Token& token)
{
    return token.kind == Token::Kind::word && token.text.size() > 1 && token.text[0] == '$';
}

bool isDirective(const Token& token)
{
    return token.kind == Token::Kind::word && token.text.size() > 1 && token.text[0] == '#';
}

std::string describe(const Token& token)
{
    switch (token.kind) {
    case Token::Kind::word: return "word '" + token.text + "'";
    case Token::Kind::string: return "string " + renderToken(token);
    case Token::Kind::number: return "number '" + token.text + "'";
    case Token::Kind::punctuation: break;
    }
    return "'" + token.text + "'";
}

std::string readText(const fs::path& file, const SourcePosition& requestedAt, const std::string& what)
{
    std::error_code ec;
    if (!fs::is_regular_file(file, ec)) {
        const bool exists = fs::exists(file, ec);
        throw Error("cannot open " + what + " '" + file.string() + "': "
                        + (exists ? "not a regular file" : "no such file"),
                    requestedAt);
    }
    std::ifstream in(file, std::ios::binary);
    std::ostringstream content;
    content << in.rdbuf();
    if (!in) {
        throw Error("cannot read " + what + " '" + file.string() + "'", requestedAt);
    }
    return content.str();
}

// Entries and tokens in a dictionary, sub-dictionaries included: the cost of copying it.
std::size_t copySize(const Dictionary& dict)
{
    std::size_t size = 0;
    for (const auto& e : dict.entries()) {
        size += 1 + (e.isDict() ? copySize(e.dict()) : e.tokens().size());
    }
    return size;
}

// Later entries override earlier ones; two sub-dictionaries merge key by key.
void merge(Dictionary& into, Entry entry)
{
    if (entry.isDict() && into.isDict(entry.keyword())) {
        Dictionary& existing = into.setDict(entry.keyword());
        for (const auto& child : entry.dict().entries()) {
            merge(existing, child);
        }
        return;
    }
    into.add(std::move(entry));
}

class Parser {
public:
    void parseFile(std::string_view text, const std::string& fileName, Dictionary& into)
    {
        includeChain_.push_back(fileName);
        includeIdentities_.push_back(identity(fileName));
        std::vector<Token> tokens = tokenizeDictionary(text, fileName);
        std::size_t pos = 0;
        scopes_.push_back(&into);
        parseEntries(tokens, pos, into, nullptr);
        scopes_.pop_back();
        includeChain_.pop_back();
        includeIdentities_.pop_back();
    }

private:
    static fs::path identity(const std::string& fileName)
    {
        std::error_code ec;
        fs::path canonical = fs::weakly_canonical(fs::path(fileName), ec);
        return ec ? fs::path(fileName).lexically_normal() : canonical;
    }

    // Reads entries until the end of the tokens, or until the '}' closing `opening`.
    void parseEntries(std::vector<Token>& tokens, std::size_t& pos, Dictionary& dict,
                      const Token* opening)
    {
        while (pos < tokens.size()) {
            const Token& token = tokens[pos];
            if (isPunctuation(token, "}")) {
                if (!opening) {
                    throw Error("unexpected '}': no sub-dictionary is open", token.where);
                }
                ++pos;
                return;
            }
            if (isPunctuation(token, ";")) {
                ++pos;
            } else if (isDirective(token)) {
                parseDirective(tokens, pos, dict);
            } else if (isMacro(token)) {
                mergeMacro(tokens, pos, dict);
            } else if (token.kind == Token::Kind::word || token.kind == Token::Kind::string) {
                parseEntry(tokens, pos, dict);
            } else {
                throw Error("expected a keyword, found " + describe(token), token.where);
            }
        }
        if (opening) {
            throw Error("sub-dictionary '" + dict.name() + "' is not closed: expected '}' before the end of the file",
                        opening->where);
        }
    }

    void parseDirective(std::vector<Token>& tokens, std::size_t& pos, Dictionary& dict)
    {
        const Token& directive = tokens[pos++];
        const bool fromEtc = directive.text == "#includeEtc";
        if (directive.text != "#include" && !fromEtc) {
            throw Error("unknown directive '" + directive.text +
                            "' (only #include and #includeEtc are supported)",
                        directive.where);
        }
        if (pos >= tokens.size() || tokens[pos].kind != Token::Kind::string) {
            throw Error("expected a quoted file name after " + directive.text + ", found "
                            + (pos < tokens.size() ? describe(tokens[pos]) : std::string("the end of the file")),
                        directive.where);
        }
        const fs::path name = tokens[pos++].text;
        const fs::path includer = directive.where.file;
        const fs::path file = fromEtc ? etcFile(name, directive.where)
                              : name.is_absolute() ? name
                                                   : (includer.parent_path() / name).lexically_normal();
        const fs::path fileIdentity = identity(file.string());
        for (std::size_t i = 0; i < includeIdentities_.size(); ++i) {
            if (includeIdentities_[i] == fileIdentity) {
                std::string chain;
                for (std::size_t j = i; j < includeChain_.size(); ++j) {
                    chain += includeChain_[j] + " -> ";
                }
                throw Error("include cycle: " + chain + file.string(), directive.where);
            }
        }
        const std::string text = readText(file, directive.where, "include file");
        includeChain_.push_back(file.string());
        includeIdentities_.push_back(fileIdentity);
        std::vector<Token> included = tokenizeDictionary(text, file.string());
        std::size_t includedPos = 0;
        parseEntries(included, includedPos, dict, nullptr);
        includeChain_.pop_back();
        includeIdentities_.pop_back();
    }

    // `$dict` standing as an entry: its entries are merged into this dictionary.
    void mergeMacro(std::vector<Token>& tokens, std::size_t& pos, Dictionary& dict)
    {
        const Token& macro = tokens[pos++];
        const Entry& referenced = resolve(macro);
        if (!referenced.isDict()) {
            throw Error("macro '" + macro.text + "' stands as an entry but names a value, not a sub-dictionary",
                        macro.where);
        }
        spendCopies(copySize(referenced.dict()), macro);
        const Dictionary source = referenced.dict();  // a copy: merging may touch the original
        for (const auto& e : source.entries()) {
            merge(dict, e);
        }
        if (pos < tokens.size() && isPunctuation(tokens[pos], ";")) {
            ++pos;
        }
    }

    void parseEntry(std::vector<Token>& tokens, std::size_t& pos, Dictionary& dict)
    {
        const Token& keyword = tokens[pos++];
        if (pos >= tokens.size()) {
            throw Error("keyword '" + keyword.text + "' is followed by the end of the file: expected a value and ';' or a sub-dictionary",
                        keyword.where);
        }
        if (isPunctuation(tokens[pos], "{")) {
            const Token& opening = tokens[pos++];
            if (scopes_.size() > maxNesting) {
                throw Error("sub-dictionaries nested deeper than " + std::to_string(maxNesting) + " levels",
                            opening.where);
            }
            Dictionary child(dict.name().empty() ? keyword.text : dict.name() + "." + keyword.text,
                             keyword.where);
            scopes_.push_back(&child);
            parseEntries(tokens, pos, child, &opening);
            scopes_.pop_back();
            merge(dict, Entry(keyword.text, std::move(child), keyword.where));
            return;
        }
        std::vector<Token> value = parseValue(tokens, pos, keyword);
        if (value.size() == 1 && isMacro(value[0])) {
            const Entry& referenced = resolve(value[0]);
            if (referenced.isDict()) {
                spendCopies(copySize(referenced.dict()), value[0]);
                Dictionary copy = referenced.dict();
                merge(dict, Entry(keyword.text, std::move(copy), keyword.where));
                return;
            }
        }
        merge(dict, Entry(keyword.text, expandMacros(std::move(value)), keyword.where));
    }

    // The tokens up to the ';' that ends the value, with brackets balanced (moved out of
    // `tokens`: long lists are not copied).
    static std::vector<Token> parseValue(std::vector<Token>& tokens, std::size_t& pos, const Token& keyword)
    {
        std::vector<Token> value;
        std::vector<Token> open;  // copies: the tokens themselves move into `value`
        const std::string which = "the value of keyword '" + keyword.text + "'";
        while (true) {
            if (pos >= tokens.size()) {
                if (!open.empty()) {
                    throw Error("'" + open.back().text + "' in " + which + " is not closed before the end of the file",
                                open.back().where);
                }
                throw Error("expected ';' after " + which + ", found the end of the file", lastLine(value, keyword));
            }
            const Token& token = tokens[pos++];
            if (token.kind == Token::Kind::punctuation) {
                const char c = token.text[0];
                if (c == ';' && open.empty()) {
                    return value;
                }
                if (c == '(' || c == '[') {
                    if (open.size() >= maxNesting) {
                        throw Error("lists nested deeper than " + std::to_string(maxNesting) + " levels in " + which,
                                    token.where);
                    }
                    open.push_back(token);
                } else if (c == ')' || c == ']') {
                    const char expected = c == ')' ? '(' : '[';
                    if (open.empty()) {
                        throw Error("unbalanced '" + token.text + "' in " + which, token.where);
                    }
                    if (open.back().text[0] != expected) {
                        throw Error("'" + token.text + "' closes the '" + open.back().text + "' of line "
                                        + std::to_string(open.back().where.line) + " in " + which,
                                    token.where);
                    }
                    open.pop_back();
                } else if (c == ';') {
                    throw Error("';' inside the unclosed '" + open.back().text + "' of line "
                                    + std::to_string(open.back().where.line) + " in " + which,
                                token.where);
                } else if (c == '{') {
                    // Most likely the next entry's keyword was swallowed: `a 1 <newline> b { }`.
                    const SourcePosition missing = value.size() >= 2 ? value[value.size() - 2].where : keyword.where;
                    throw Error("unexpected '{' in " + which + " (missing ';' at line "
                                    + std::to_string(missing.line) + "?)",
                                token.where);
                } else if (c == '}') {
                    throw Error("expected ';' after " + which + ", found '}'", lastLine(value, keyword));
                }
            } else if (isDirective(token)) {
                throw Error("directive '" + token.text + "' inside " + which, token.where);
            }
            value.push_back(std::move(tokens[pos - 1]));
        }
    }

    static SourcePosition lastLine(const std::vector<Token>& value, const Token& keyword)
    {
        return value.empty() ? keyword.where : value.back().where;
    }

    std::vector<Token> expandMacros(std::vector<Token> value)
    {
        if (std::none_of(value.begin(), value.end(), isMacro)) {
            return value;
        }
        std::vector<Token> expanded;
        expanded.reserve(value.size());
        for (const Token& token : value) {
            if (!isMacro(token)) {
                expanded.push_back(token);
                continue;
            }
            const Entry& referenced = resolve(token);
            if (referenced.isDict()) {
                throw Error("macro '" + token.text + "' names a sub-dictionary; it can only stand alone as a value or an entry",
                            token.where);
            }
            spendCopies(referenced.tokens().size(), token);
            // Spliced tokens take the macro's position: errors point at where they are used.
            for (Token spliced : referenced.tokens()) {
                spliced.where = token.where;
                expanded.push_back(std::move(spliced));
            }
        }
        return expanded;
    }

    // `$a.b.c` from the innermost dictionary outwards (`$:a.b` from the top level); a
    // keyword that itself contains dots is found when the dotted path is not.
    const Entry& resolve(const Token& macro) const
    {
        std::string_view name = std::string_view(macro.text).substr(1);
        const bool fromTop = !name.empty() && name[0] == ':';
        if (fromTop) {
            name.remove_prefix(1);
        }
        const std::size_t innermost = fromTop ? 0 : scopes_.size() - 1;
        for (std::size_t level = innermost + 1; level-- > 0;) {
            if (const Entry* e = findPath(*scopes_[level], name)) {
                return *e;
            }
            if (const Entry* e = scopes_[level]->findEntry(name)) {
                return *e;
            }
        }
        throw Error("unknown macro '" + macro.text + "': no keyword '" + std::string(name) + "' in dictionary '"
                        + scopes_[innermost]->name() + "'" + (fromTop ? "" : " or its parents"),
                    macro.where);
    }

    static const Entry* findPath(const Dictionary& dict, std::string_view path)
    {
        const Dictionary* current = &dict;
        while (true) {
            const std::size_t dot = path.find('.');
            const Entry* e = current->findEntry(path.substr(0, dot));
            if (!e || dot == std::string_view::npos) {
                return e;
            }
            if (!e->isDict()) {
                return nullptr;
            }
            current = &e->dict();
            path.remove_prefix(dot + 1);
        }
    }

    void spendCopies(std::size_t count, const Token& macro)
    {
        macroCopies_ += count;
        if (macroCopies_ > maxMacroCopies) {
            throw Error("macro '" + macro.text + "': macros have copied more than " + std::to_string(maxMacroCopies)
                            + " tokens in this file (macros copying macros?)",
                        macro.where);
        }
    }

    std::size_t macroCopies_ = 0;
    std::vector<Dictionary*> scopes_;
    std::vector<std::string> includeChain_;
    std::vector<fs::path> includeIdentities_;
};

std::string dictionaryName(const std::string& fileName)
{
    return fs::path(fileName).filename().string();
}

} // namespace

Dictionary Dictionary::parse(std::string_view text, const std::string& fileName)
{
    Dictionary dict(dictionaryName(fileName), SourcePosition{fileName, 0});
    Parser().parseFile(text, fileName, dict);
    return dict;
}

Dictionary Dictionary::readFile(const std::filesystem::path& file)
{
    return parse(readText(file, SourcePosition{}, "dictionary file"), file.string());
}

} // namespace mps
