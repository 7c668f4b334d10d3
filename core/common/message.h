#pragma once
/// @file message.h
/// @brief Reading and writing the caller-owned gaze_message_t buffer of the plugin ABI.

#include <gaze/status.h>

#include <cstring>
#include <string>

namespace gaze {

/// @brief Copies `text` into `message`, truncated to its capacity; a NULL buffer is ignored.
inline void write_message(gaze_message_t *message, const std::string &text) noexcept {
   if (!message || !message->text || message->capacity == 0) return;
   const size_t n = text.size() < message->capacity - 1 ? text.size() : message->capacity - 1;
   std::memcpy(message->text, text.data(), n);
   message->text[n] = '\0';
}

/// @brief A message buffer the host hands to a plugin, with the text it wrote afterwards.
class MessageBuffer {
public:
   MessageBuffer() noexcept { buffer_[0] = '\0'; }
   gaze_message_t *get() noexcept {
      buffer_[0] = '\0';
      message_ = {buffer_, sizeof buffer_};
      return &message_;
   }
   /// @brief What the plugin wrote, bounded by the capacity even if it forgot the NUL.
   std::string text() const {
      return std::string(buffer_, strnlen(buffer_, sizeof buffer_ - 1));
   }
   /// @brief The text, or `fallback` when the plugin wrote nothing.
   std::string text_or(const std::string &fallback) const {
      std::string t = text();
      return t.empty() ? fallback : t;
   }

private:
   char buffer_[2048];
   gaze_message_t message_{};
};

} // namespace gaze
