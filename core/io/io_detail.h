#pragma once
/// @file io_detail.h
/// @brief Internal to core/io: whole-file reads, atomic writes, a header line reader, strict number
/// parsing and the "file: byte N: …" / "file: line N: …" error messages every reader uses.

#include "core/common/error.h"

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <functional>
#include <ostream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace gaze::io::detail {

/// @brief The whole file as bytes. Throws GAZE_ERROR_NOT_FOUND when it does not exist and
/// GAZE_ERROR_IO when it cannot be read (a directory, a FIFO or device, a read error), naming `path`.
std::string read_file_bytes(const std::string &path);

/// @brief Writes `path` atomically: `body` writes into a temporary file beside it, which is flushed,
/// fsync'd and renamed over `path`; the directory is fsync'd too. On any failure (including an
/// exception from `body`) the temporary file is removed and `path` is left as it was.
/// Throws GAZE_ERROR_IO naming `path` and the reason.
void write_file_atomically(const std::string &path, const std::function<void(std::ostream &)> &body);

/// @brief Throws GAZE_ERROR_IO "<name>: byte <offset>: <problem>".
[[noreturn]] void fail_at_byte(const std::string &name, std::uint64_t offset, const std::string &problem);
/// @brief Throws GAZE_ERROR_IO "<name>: line <line>: <problem>".
[[noreturn]] void fail_at_line(const std::string &name, std::uint64_t line, const std::string &problem);

/// @brief `text` quoted for a message: at most 40 characters, control and non-ASCII bytes as \xNN.
std::string quoted(std::string_view text);

/// @brief One line of a text header or an ASCII body.
struct Line {
   std::string_view text;    ///< without the '\n' and a trailing '\r'
   std::uint64_t number = 0; ///< 1-based
   std::size_t offset = 0;   ///< byte offset of the line's first character
   bool terminated = false;  ///< false when the file ended before a '\n'
};

/// @brief Splits a byte buffer into lines, keeping the byte offset of what follows.
class LineReader {
public:
   LineReader(std::string_view bytes, std::size_t start = 0, std::uint64_t first_line = 1)
      : bytes_(bytes), pos_(start), next_number_(first_line) {}

   /// @brief The next line, or false at the end of the buffer.
   bool next(Line &line);
   /// @brief Offset of the first byte not yet returned (just after the last line's '\n').
   std::size_t offset() const { return pos_; }
   /// @brief Number the next line will get.
   std::uint64_t next_number() const { return next_number_; }

private:
   std::string_view bytes_;
   std::size_t pos_;
   std::uint64_t next_number_;
};

/// @brief `text` without leading and trailing spaces and tabs.
std::string_view trim(std::string_view text);
/// @brief Whitespace-separated tokens (spaces and tabs).
std::vector<std::string_view> split_words(std::string_view text);

/// @brief A decimal unsigned integer, all of `text`, no sign; false on anything else or overflow.
bool parse_u64(std::string_view text, std::uint64_t &value);
/// @brief A decimal signed integer, all of `text`, optional '+' or '-'.
bool parse_i64(std::string_view text, std::int64_t &value);
/// @brief A decimal floating-point number (optional sign, digits, '.', exponent) or nan/inf, all of
/// `text`; locale-independent. Hexadecimal floats are refused so every reader of the file agrees.
bool parse_double(std::string_view text, double &value);
/// @brief As parse_double, rounded to float (finite values beyond float range become ±inf).
bool parse_float(std::string_view text, float &value);

/// @brief Shortest text that reads back to exactly `value` ("nan", "inf", "-inf" for non-finite).
std::string format_double(double value);
/// @brief Shortest text that reads back to exactly `value` as a float.
std::string format_float(float value);

/// @brief Byte order of multi-byte values in a binary body.
enum class ByteOrder { little, big };

/// @brief Reads a `T` (arithmetic, 1–8 bytes) stored with `order` at `p`.
template <class T> T load_scalar(const char *p, ByteOrder order) {
   unsigned char b[sizeof(T)];
   std::memcpy(b, p, sizeof(T));
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__
   const bool swap = order == ByteOrder::little;
#else
   const bool swap = order == ByteOrder::big;
#endif
   if (swap)
      for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
   T value;
   std::memcpy(&value, b, sizeof(T));
   return value;
}

/// @brief Appends `value` in little-endian byte order to `out`.
template <class T> void append_little_endian(std::string &out, T value) {
   unsigned char b[sizeof(T)];
   std::memcpy(b, &value, sizeof(T));
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__
   for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
#endif
   out.append(reinterpret_cast<const char *>(b), sizeof(T));
}

} // namespace gaze::io::detail
