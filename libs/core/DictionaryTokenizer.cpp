#include "core/DictionaryTokenizer.hpp"

#include <charconv>
#include <cstdio>

namespace mps {

namespace {

bool isPunctuation(char c)
{
    return c == '{' || c == '}' || c == '(' || c == ')' || c == '[' || c == ']' || c == ';';
}

bool isSpace(char c)
{
    return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v';
}

bool isWordCharacter(char c)
{
    const auto code = static_cast<unsigned char>(c);
    return code > 0x20 && code < 0x7f && !isPunctuation(c) && c != '"' && c != '\'';
}

bool isDigit(char c)
{
    return c >= '0' && c <= '9';
}

bool beginsLikeNumber(std::string_view text)
{
    std::size_t i = 0;
    if (i < text.size() && (text[i] == '+' || text[i] == '-')) {
        ++i;
    }
    if (i < text.size() && text[i] == '.') {
        ++i;
    }
    return i < text.size() && isDigit(text[i]);
}

std::string describeCharacter(char c)
{
    const auto code = static_cast<unsigned char>(c);
    if (code > 0x20 && code < 0x7f) {
        return std::string("'") + c + "'";
    }
    char buffer[8];
    std::snprintf(buffer, sizeof buffer, "0x%02x", static_cast<unsigned>(code));
    return std::string("byte ") + buffer;
}

class Tokenizer {
public:
    Tokenizer(std::string_view text, const std::string& fileName) : text_(text), file_(fileName) {}

    std::vector<Token> run()
    {
        while (pos_ < text_.size()) {
            const char c = text_[pos_];
            if (c == '\n') {
                ++line_;
                ++pos_;
            } else if (isSpace(c)) {
                ++pos_;
            } else if (startsComment("//")) {
                while (pos_ < text_.size() && text_[pos_] != '\n') {
                    ++pos_;
                }
            } else if (startsComment("/*")) {
                skipBlockComment();
            } else if (isPunctuation(c)) {
                push(Token::Kind::punctuation, std::string(1, c));
                ++pos_;
            } else if (c == '"') {
                readString();
            } else if (isWordCharacter(c)) {
                readWord();
            } else {
                throw Error("unexpected character " + describeCharacter(c), here());
            }
        }
        return std::move(tokens_);
    }

private:
    SourcePosition here() const { return {file_, line_}; }

    bool startsComment(std::string_view opener) const
    {
        return text_.compare(pos_, opener.size(), opener) == 0;
    }

    void push(Token::Kind kind, std::string text)
    {
        tokens_.push_back(Token{kind, std::move(text), here()});
    }

    void skipBlockComment()
    {
        const SourcePosition opened = here();
        pos_ += 2;
        while (pos_ < text_.size() && !startsComment("*/")) {
            if (text_[pos_] == '\n') {
                ++line_;
            }
            ++pos_;
        }
        if (pos_ >= text_.size()) {
            throw Error("unterminated comment: '/*' without a closing '*/'", opened);
        }
        pos_ += 2;
    }

    void readString()
    {
        ++pos_;
        std::string value;
        while (true) {
            if (pos_ >= text_.size() || text_[pos_] == '\n') {
                throw Error("unterminated string: no closing '\"' on this line", here());
            }
            const char c = text_[pos_++];
            if (c == '"') {
                break;
            }
            if (c == '\\' && pos_ < text_.size() && text_[pos_] != '\n') {
                const char escaped = text_[pos_++];
                switch (escaped) {
                case '"': value += '"'; break;
                case '\\': value += '\\'; break;
                case 'n': value += '\n'; break;
                case 't': value += '\t'; break;
                default: value += '\\'; value += escaped; break;
                }
            } else {
                value += c;
            }
        }
        push(Token::Kind::string, std::move(value));
    }

    void readWord()
    {
        const std::size_t begin = pos_;
        while (pos_ < text_.size() && isWordCharacter(text_[pos_]) && !startsComment("//")
               && !startsComment("/*")) {
            ++pos_;
        }
        std::string word(text_.substr(begin, pos_ - begin));
        if (word == "$") {
            throw Error("expected a keyword after '$'", here());
        }
        if (word == "#") {
            throw Error("expected a directive name after '#'", here());
        }
        if (word[0] != '$' && word[0] != '#' && beginsLikeNumber(word)) {
            if (!isNumberText(word)) {
                throw Error("bad number '" + word + "'", here());
            }
            push(Token::Kind::number, std::move(word));
            return;
        }
        push(Token::Kind::word, std::move(word));
    }

    std::string_view text_;
    std::string file_;
    std::size_t pos_ = 0;
    int line_ = 1;
    std::vector<Token> tokens_;
};

} // namespace

std::vector<Token> tokenizeDictionary(std::string_view text, const std::string& fileName)
{
    return Tokenizer(text, fileName).run();
}

bool isNumberText(std::string_view text)
{
    if (!beginsLikeNumber(text)) {
        return false;
    }
    if (text[0] == '+') {
        text.remove_prefix(1);
    }
    double value = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    return error == std::errc() && end == text.data() + text.size();
}

bool isIntegerText(std::string_view text)
{
    return isNumberText(text) && text.find_first_of(".eE") == std::string_view::npos;
}

std::string renderToken(const Token& token)
{
    if (token.kind != Token::Kind::string) {
        return token.text;
    }
    std::string quoted = "\"";
    for (const char c : token.text) {
        switch (c) {
        case '"': quoted += "\\\""; break;
        case '\\': quoted += "\\\\"; break;
        case '\n': quoted += "\\n"; break;
        case '\t': quoted += "\\t"; break;
        default: quoted += c; break;
        }
    }
    return quoted + '"';
}

std::string renderTokens(const std::vector<Token>& tokens, std::size_t begin, std::size_t end)
{
    std::string text;
    for (std::size_t i = begin; i < end && i < tokens.size(); ++i) {
        const Token& token = tokens[i];
        if (i > begin) {
            const Token& previous = tokens[i - 1];
            const bool afterOpening = previous.kind == Token::Kind::punctuation
                                      && (previous.text == "(" || previous.text == "[");
            const bool beforeClosing = token.kind == Token::Kind::punctuation
                                       && (token.text == ")" || token.text == "]" || token.text == ";");
            const bool countThenList = previous.kind == Token::Kind::number
                                       && token.kind == Token::Kind::punctuation && token.text == "(";
            if (!afterOpening && !beforeClosing && !countThenList) {
                text += ' ';
            }
        }
        text += renderToken(token);
    }
    return text;
}

bool isPlainWord(std::string_view text)
{
    if (text.empty() || text[0] == '$' || text[0] == '#' || beginsLikeNumber(text)) {
        return false;
    }
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (!isWordCharacter(text[i])) {
            return false;
        }
        if (text[i] == '/' && i + 1 < text.size() && (text[i + 1] == '/' || text[i + 1] == '*')) {
            return false;
        }
    }
    return true;
}

} // namespace mps
