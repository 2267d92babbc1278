#pragma once
// What the mesh file formats (detail/*File.cpp) share: words of a text format,
// numbers that must be whole and finite, little-endian values, and writing a file
// that appears complete or not at all.

#include <cctype>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <ostream>
#include <string_view>

#include "common/Expected.h"

namespace osteon::mesh::detail {

// Whitespace-separated words, for the text formats.
class Words {
 public:
  explicit Words(std::string_view text, size_t from = 0) : text_(text), pos_(from) {}
  // The next word of the current line (empty at the line's end); ends the line with nextLine().
  std::string_view next() {
    while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\t' || text_[pos_] == '\r')) ++pos_;
    const size_t start = pos_;
    while (pos_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
    return text_.substr(start, pos_ - start);
  }
  // Any next word, across line ends; empty at the end of the text.
  std::string_view nextAnywhere() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) {
      line_ += text_[pos_] == '\n';
      ++pos_;
    }
    return next();
  }
  bool nextLine() {
    const size_t end = text_.find('\n', pos_);
    if (end == std::string_view::npos) {
      pos_ = text_.size();
      return false;
    }
    pos_ = end + 1;
    ++line_;
    return true;
  }
  bool atEnd() const { return pos_ >= text_.size(); }
  size_t line() const { return line_; }

 private:
  std::string_view text_;
  size_t pos_;
  size_t line_ = 1;
};

std::optional<double> number(std::string_view word);                 // finite, the whole word
std::optional<long long> integer(std::string_view word);             // base 10, the whole word, in range
bool startsWithWord(std::string_view bytes, std::string_view word);  // after leading whitespace
uint32_t littleEndian32(const unsigned char* p);
float littleEndianFloat(const unsigned char* p);

template <class T>
void putBinary(std::ostream& out, T value) {
  out.write(reinterpret_cast<const char*>(&value), sizeof value);
}

// Writes `path` through `write` into a temporary file beside it, renamed when complete.
Status writeFileAtomically(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write);

}  // namespace osteon::mesh::detail
