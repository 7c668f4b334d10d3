#include "core/io/io_detail.h"

#include <atomic>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace gaze::io::detail {

namespace {

std::string errno_text(int error) { return std::strerror(error); }

/// Closes a descriptor when it goes out of scope.
struct FdCloser {
   int fd;
   ~FdCloser() {
      if (fd >= 0) ::close(fd);
   }
};

bool is_digit(char c) { return c >= '0' && c <= '9'; }

bool equals_ignoring_case(std::string_view a, std::string_view b) {
   if (a.size() != b.size()) return false;
   for (std::size_t i = 0; i < a.size(); ++i)
      if (std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i]))) return false;
   return true;
}

/// Decimal syntax check; `decimal_exponent` estimates log10 of the magnitude (for out-of-range results).
bool is_decimal_number(std::string_view t, long &decimal_exponent) {
   std::size_t i = 0;
   long digits_before_point = 0;
   long leading_zeros_after_point = 0;
   bool any_digit = false, nonzero_seen = false;
   while (i < t.size() && is_digit(t[i])) {
      any_digit = true;
      if (t[i] != '0') nonzero_seen = true;
      if (nonzero_seen) ++digits_before_point;
      ++i;
   }
   if (i < t.size() && t[i] == '.') {
      ++i;
      while (i < t.size() && is_digit(t[i])) {
         any_digit = true;
         if (!nonzero_seen) {
            if (t[i] == '0') ++leading_zeros_after_point;
            else nonzero_seen = true;
         }
         ++i;
      }
   }
   if (!any_digit) return false;
   long exponent = 0;
   if (i < t.size() && (t[i] == 'e' || t[i] == 'E')) {
      ++i;
      bool negative = false;
      if (i < t.size() && (t[i] == '+' || t[i] == '-')) negative = t[i++] == '-';
      if (i >= t.size() || !is_digit(t[i])) return false;
      while (i < t.size() && is_digit(t[i])) {
         if (exponent < 100000) exponent = exponent * 10 + (t[i] - '0');
         ++i;
      }
      if (negative) exponent = -exponent;
   }
   if (i != t.size()) return false;
   decimal_exponent = exponent + (digits_before_point > 0 ? digits_before_point : -leading_zeros_after_point);
   return true;
}

template <class T> bool parse_real(std::string_view text, T &value) {
   if (text.empty()) return false;
   bool negative = false;
   std::string_view body = text;
   if (body[0] == '+' || body[0] == '-') {
      negative = body[0] == '-';
      body.remove_prefix(1);
   }
   if (equals_ignoring_case(body, "nan")) {
      value = std::numeric_limits<T>::quiet_NaN();
      return true;
   }
   if (equals_ignoring_case(body, "inf") || equals_ignoring_case(body, "infinity")) {
      value = negative ? -std::numeric_limits<T>::infinity() : std::numeric_limits<T>::infinity();
      return true;
   }
   long decimal_exponent = 0;
   if (!is_decimal_number(body, decimal_exponent)) return false;
   T parsed{};
   const auto result = std::from_chars(body.data(), body.data() + body.size(), parsed, std::chars_format::general);
   if (result.ptr != body.data() + body.size()) return false;
   if (result.ec == std::errc::result_out_of_range) {
      parsed = decimal_exponent > 0 ? std::numeric_limits<T>::infinity() : T(0);
   } else if (result.ec != std::errc()) {
      return false;
   }
   value = negative ? -parsed : parsed;
   return true;
}

template <class T> std::string format_real(T value) {
   if (std::isnan(value)) return "nan";
   char buffer[64];
   const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
   return std::string(buffer, result.ptr);
}

} // namespace

std::string read_file_bytes(const std::string &path) {
   const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
   if (fd < 0) {
      const int error = errno;
      if (error == ENOENT) fail(GAZE_ERROR_NOT_FOUND, path + ": no such file");
      fail(GAZE_ERROR_IO, path + ": cannot open: " + errno_text(error));
   }
   FdCloser closer{fd};
   struct stat st {};
   if (::fstat(fd, &st) != 0) fail(GAZE_ERROR_IO, path + ": cannot stat: " + errno_text(errno));
   if (S_ISDIR(st.st_mode)) fail(GAZE_ERROR_IO, path + ": is a directory, not a file");
   // A FIFO or device (/dev/zero) could stream without end: only regular files are read.
   if (!S_ISREG(st.st_mode)) fail(GAZE_ERROR_IO, path + ": is not a regular file");
   std::string bytes;
   if (st.st_size > 0) bytes.reserve(static_cast<std::size_t>(st.st_size));
   char buffer[1 << 16];
   for (;;) {
      const ssize_t n = ::read(fd, buffer, sizeof buffer);
      if (n < 0) {
         if (errno == EINTR) continue;
         fail(GAZE_ERROR_IO, path + ": read failed at byte " + std::to_string(bytes.size()) + ": " + errno_text(errno));
      }
      if (n == 0) break;
      bytes.append(buffer, static_cast<std::size_t>(n));
   }
   return bytes;
}

void write_file_atomically(const std::string &path, const std::function<void(std::ostream &)> &body) {
   static std::atomic<unsigned> counter{0};
   const std::string temporary =
      path + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter.fetch_add(1));
   try {
      {
         std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
         if (!out) fail(GAZE_ERROR_IO, path + ": cannot create temporary file " + temporary + ": " + errno_text(errno));
         body(out);
         out.flush();
         if (!out) fail(GAZE_ERROR_IO, path + ": writing " + temporary + " failed: " + errno_text(errno));
         out.close();
         if (!out) fail(GAZE_ERROR_IO, path + ": closing " + temporary + " failed: " + errno_text(errno));
      }
      // fsync through a second descriptor: the data reaches the disk before the rename makes it visible.
      {
         const int fd = ::open(temporary.c_str(), O_RDONLY | O_CLOEXEC);
         if (fd < 0) fail(GAZE_ERROR_IO, path + ": cannot reopen " + temporary + ": " + errno_text(errno));
         FdCloser closer{fd};
         if (::fsync(fd) != 0) fail(GAZE_ERROR_IO, path + ": fsync of " + temporary + " failed: " + errno_text(errno));
      }
      if (::rename(temporary.c_str(), path.c_str()) != 0)
         fail(GAZE_ERROR_IO, path + ": cannot rename " + temporary + " to it: " + errno_text(errno));
   } catch (...) {
      ::unlink(temporary.c_str());
      throw;
   }
   // Best effort: make the rename itself durable.
   std::string directory = std::filesystem::path(path).parent_path().string();
   if (directory.empty()) directory = ".";
   const int dir_fd = ::open(directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
   if (dir_fd >= 0) {
      ::fsync(dir_fd);
      ::close(dir_fd);
   }
}

void fail_at_byte(const std::string &name, std::uint64_t offset, const std::string &problem) {
   fail(GAZE_ERROR_IO, name + ": byte " + std::to_string(offset) + ": " + problem);
}

void fail_at_line(const std::string &name, std::uint64_t line, const std::string &problem) {
   fail(GAZE_ERROR_IO, name + ": line " + std::to_string(line) + ": " + problem);
}

std::string quoted(std::string_view text) {
   static const char hex[] = "0123456789abcdef";
   std::string out = "'";
   const std::size_t shown = text.size() > 40 ? 40 : text.size();
   for (std::size_t i = 0; i < shown; ++i) {
      const unsigned char c = static_cast<unsigned char>(text[i]);
      if (c >= 0x20 && c < 0x7f && c != '\\') {
         out += static_cast<char>(c);
      } else {
         out += "\\x";
         out += hex[c >> 4];
         out += hex[c & 15];
      }
   }
   if (shown < text.size()) out += "...";
   return out + "'";
}

bool LineReader::next(Line &line) {
   if (pos_ >= bytes_.size()) return false;
   const std::size_t end = bytes_.find('\n', pos_);
   line.offset = pos_;
   line.number = next_number_++;
   line.terminated = end != std::string_view::npos;
   std::size_t stop = line.terminated ? end : bytes_.size();
   pos_ = line.terminated ? end + 1 : bytes_.size();
   if (stop > line.offset && bytes_[stop - 1] == '\r') --stop;
   line.text = bytes_.substr(line.offset, stop - line.offset);
   return true;
}

std::string_view trim(std::string_view text) {
   while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
   while (!text.empty() && (text.back() == ' ' || text.back() == '\t')) text.remove_suffix(1);
   return text;
}

std::vector<std::string_view> split_words(std::string_view text) {
   std::vector<std::string_view> words;
   std::size_t i = 0;
   while (i < text.size()) {
      while (i < text.size() && (text[i] == ' ' || text[i] == '\t')) ++i;
      const std::size_t start = i;
      while (i < text.size() && text[i] != ' ' && text[i] != '\t') ++i;
      if (i > start) words.push_back(text.substr(start, i - start));
   }
   return words;
}

bool parse_u64(std::string_view text, std::uint64_t &value) {
   if (text.empty() || !is_digit(text[0])) return false;
   const auto result = std::from_chars(text.data(), text.data() + text.size(), value, 10);
   return result.ec == std::errc() && result.ptr == text.data() + text.size();
}

bool parse_i64(std::string_view text, std::int64_t &value) {
   if (!text.empty() && text[0] == '+') text.remove_prefix(1);
   if (text.empty() || !(is_digit(text[0]) || (text[0] == '-' && text.size() > 1 && is_digit(text[1])))) return false;
   const auto result = std::from_chars(text.data(), text.data() + text.size(), value, 10);
   return result.ec == std::errc() && result.ptr == text.data() + text.size();
}

bool parse_double(std::string_view text, double &value) { return parse_real(text, value); }
bool parse_float(std::string_view text, float &value) { return parse_real(text, value); }

std::string format_double(double value) { return format_real(value); }
std::string format_float(float value) { return format_real(value); }

} // namespace gaze::io::detail
