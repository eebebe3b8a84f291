// Building dictionaries in memory and writing them in OpenFOAM's layout, so that reading
// the text back gives the same tree and bit-identical scalars.

#include "core/Application.hpp"
#include "core/AtomicFile.hpp"
#include "core/Dictionary.hpp"
#include "core/DictionaryTokenizer.hpp"

#include <charconv>
#include <cmath>

namespace fs = std::filesystem;

namespace mps {

const char* const foamFileFooter =
    "// ************************************************************************* //\n";

namespace {

// Values start in this column, as OpenFOAM's writeKeyword pads them.
constexpr std::size_t keywordWidth = 16;
// Lists whose one-line form is longer than this are written one element per line.
constexpr std::size_t maxLineLength = 80;

Token punctuation(const char* text)
{
    return Token{Token::Kind::punctuation, text, {}};
}

// Shortest text that reads back to the same double (std::to_chars' round-trip guarantee).
std::string scalarText(scalar value, const std::string& keyword)
{
    if (!std::isfinite(value)) {
        throw Error("cannot write keyword '" + keyword + "': the value is not finite");
    }
    char buffer[64];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    return std::string(buffer, result.ptr);
}

void appendTokens(std::vector<Token>& out, scalar value, const std::string& keyword)
{
    out.push_back(Token{Token::Kind::number, scalarText(value, keyword), {}});
}

void appendTokens(std::vector<Token>& out, label value, const std::string&)
{
    out.push_back(Token{Token::Kind::number, std::to_string(value), {}});
}

void appendTokens(std::vector<Token>& out, int value, const std::string&)
{
    out.push_back(Token{Token::Kind::number, std::to_string(value), {}});
}

void appendTokens(std::vector<Token>& out, bool value, const std::string&)
{
    out.push_back(Token{Token::Kind::word, value ? "true" : "false", {}});
}

void appendTokens(std::vector<Token>& out, const std::string& value, const std::string&)
{
    out.push_back(Token{isPlainWord(value) ? Token::Kind::word : Token::Kind::string, value, {}});
}

void appendTokens(std::vector<Token>& out, const Vector& value, const std::string& keyword)
{
    out.push_back(punctuation("("));
    for (int i = 0; i < 3; ++i) {
        appendTokens(out, value[i], keyword);
    }
    out.push_back(punctuation(")"));
}

template <class T>
void appendTokens(std::vector<Token>& out, const std::vector<T>& values, const std::string& keyword)
{
    out.push_back(Token{Token::Kind::number, std::to_string(values.size()), {}});
    out.push_back(punctuation("("));
    for (const auto& value : values) {
        appendTokens(out, value, keyword);
    }
    out.push_back(punctuation(")"));
}

std::string keywordText(const std::string& keyword)
{
    return renderToken(Token{isPlainWord(keyword) ? Token::Kind::word : Token::Kind::string, keyword, {}});
}

bool isOpening(const Token& t)
{
    return t.kind == Token::Kind::punctuation && (t.text == "(" || t.text == "[");
}

bool isClosing(const Token& t)
{
    return t.kind == Token::Kind::punctuation && (t.text == ")" || t.text == "]");
}

// Where the outer list of a `[N] ( ... )` value opens, or npos when the value is not one list.
std::size_t outerListOpening(const std::vector<Token>& tokens)
{
    std::size_t open = 0;
    if (!tokens.empty() && tokens[0].kind == Token::Kind::number) {
        open = 1;
    }
    if (open >= tokens.size() || tokens[open].text != "(" || !isOpening(tokens[open])) {
        return std::string::npos;
    }
    int depth = 0;
    for (std::size_t i = open; i < tokens.size(); ++i) {
        depth += isOpening(tokens[i]) ? 1 : isClosing(tokens[i]) ? -1 : 0;
        if (depth == 0) {
            return i + 1 == tokens.size() ? open : std::string::npos;
        }
    }
    return std::string::npos;
}

void writeValue(std::string& out, const std::string& indent, const std::vector<Token>& tokens)
{
    const std::string line = renderTokens(tokens, 0, tokens.size());
    const std::size_t open = outerListOpening(tokens);
    if (line.size() + indent.size() + keywordWidth <= maxLineLength || open == std::string::npos) {
        out += line;
        return;
    }
    out += renderTokens(tokens, 0, open) + "\n" + indent + "(\n";
    std::size_t begin = open + 1;
    int depth = 0;
    for (std::size_t i = begin; i + 1 < tokens.size(); ++i) {
        depth += isOpening(tokens[i]) ? 1 : isClosing(tokens[i]) ? -1 : 0;
        if (depth == 0) {
            out += indent + "    " + renderTokens(tokens, begin, i + 1) + "\n";
            begin = i + 1;
        }
    }
    out += indent + ")";
}

void writeEntries(std::string& out, const Dictionary& dict, const std::string& indent, bool skipHeader)
{
    // Sub-dictionaries stand apart: a blank line before and after each.
    const auto& entries = dict.entries();
    bool blankLineBefore = true;
    for (std::size_t i = 0; i < entries.size(); ++i) {
        const Entry& e = entries[i];
        if (skipHeader && e.keyword() == "FoamFile") {
            continue;
        }
        const std::string keyword = keywordText(e.keyword());
        if (e.isDict()) {
            if (!blankLineBefore) {
                out += "\n";
            }
            out += indent + keyword + "\n" + indent + "{\n";
            writeEntries(out, e.dict(), indent + "    ", false);
            out += indent + "}\n";
            if (i + 1 < entries.size()) {
                out += "\n";
            }
            blankLineBefore = true;
            continue;
        }
        blankLineBefore = false;
        out += indent + keyword;
        if (!e.tokens().empty()) {
            out += std::string(keyword.size() < keywordWidth ? keywordWidth - keyword.size() : 1, ' ');
            writeValue(out, indent, e.tokens());
        }
        out += ";\n";
    }
}

std::string boxLine(const std::string& text)
{
    std::string line = "|  " + text;
    line.resize(78, ' ');
    return line + "|\n";
}

} // namespace

template <class T>
void Dictionary::set(const std::string& keyword, const T& value)
{
    std::vector<Token> tokens;
    appendTokens(tokens, value, keyword);
    for (auto& token : tokens) {
        token.where = where_;
    }
    add(Entry(keyword, std::move(tokens), where_));
}

#define MPS_DICTIONARY_SET_TYPE(T)                                      \
    template void Dictionary::set<T>(const std::string&, const T&);     \
    template void Dictionary::set<std::vector<T>>(const std::string&, const std::vector<T>&);

MPS_DICTIONARY_SET_TYPE(scalar)
MPS_DICTIONARY_SET_TYPE(label)
MPS_DICTIONARY_SET_TYPE(int)
MPS_DICTIONARY_SET_TYPE(bool)
MPS_DICTIONARY_SET_TYPE(std::string)
MPS_DICTIONARY_SET_TYPE(Vector)

#undef MPS_DICTIONARY_SET_TYPE

std::string Dictionary::toString() const
{
    std::string out;
    writeEntries(out, *this, "", false);
    return out;
}

void Dictionary::writeFile(const fs::path& file, const std::string& className, const std::string& objectName) const
{
    std::string text = foamFileHeader("ascii", className, objectName);
    writeEntries(text, *this, "", true);
    text += "\n";
    text += foamFileFooter;

    writeFileAtomically(file, text, "dictionary file");
}

std::string foamFileHeader(const std::string& format, const std::string& className, const std::string& objectName,
                           const std::string& extraEntries)
{
    std::string text = "/*--------------------------------*- C++ -*----------------------------------*\\\n";
    text += boxLine("mps: Moving Particle Semi-implicit");
    text += boxLine(std::string("Version: ") + version());
    text += "\\*---------------------------------------------------------------------------*/\n";
    text += "FoamFile\n{\n";
    text += "    version     2.0;\n";
    text += "    format      " + format + ";\n";
    text += "    class       " + className + ";\n";
    text += "    object      " + keywordText(objectName) + ";\n";
    std::size_t begin = 0;
    while (begin < extraEntries.size()) {
        std::size_t end = extraEntries.find('\n', begin);
        if (end == std::string::npos) {
            end = extraEntries.size();
        }
        if (end > begin) {
            text += "    " + extraEntries.substr(begin, end - begin) + "\n";
        }
        begin = end + 1;
    }
    text += "}\n";
    text += "// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //\n\n";
    return text;
}

} // namespace mps
