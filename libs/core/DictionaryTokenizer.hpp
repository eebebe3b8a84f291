#pragma once
// Description
//     The lexical rules of the dictionary format, shared by the dictionary parser and by
//     readers of files that hold more than a dictionary (field files: header, then a list).
//
//     - Whitespace separates tokens; `//` comments run to the end of the line, `/* */`
//       comments may span lines (an unterminated one is an error at the line it opens).
//     - Punctuation: `{ } ( ) [ ] ;` are tokens of their own.
//     - Quoted strings `"..."` with the escapes \" \\ \n \t (any other backslash is kept);
//       a string must close on the line it opens.
//     - A word is a run of printable ASCII characters other than punctuation, quotes and
//       the start of a comment: letters, digits and `_ . : < > , - + * / = | ! ? @ % & ^ ~ $ #`
//       (so `1e-05`, `linear<scalar>`, `p_rgh`, `a,b` are single words). A word that begins
//       like a number (a digit, or a sign or point followed by one) must be a valid number
//       and becomes a number token; `$name` is a macro and `#name` a directive (both kept
//       as word tokens with their first character). Parentheses always end a word, so
//       OpenFOAM's `div(phi,U)`-style keywords are not supported (no mps file uses them).
//     - Control characters and bytes outside ASCII are rejected outside strings and comments.
//     Every token carries the file and line it came from.

#include "core/Dictionary.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace mps {

std::vector<Token> tokenizeDictionary(std::string_view text, const std::string& fileName);

// True when `text` can be written as a bare word token that reads back as the same word
// (not a number, macro or directive).
bool isPlainWord(std::string_view text);

// Tokens as they would be written: strings quoted and escaped, single spaces between
// tokens except inside brackets and between a list's count and its '('.
std::string renderTokens(const std::vector<Token>& tokens, std::size_t begin, std::size_t end);
std::string renderToken(const Token& token);

// True when `text` is a complete number token (scalar or label).
bool isNumberText(std::string_view text);

// True for a number token without a fractional part or exponent: a label.
bool isIntegerText(std::string_view text);

} // namespace mps
