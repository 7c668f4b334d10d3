#include "core/validator/guarded_message.h"

#include <cstring>

namespace gaze::validator {

GuardedMessage::GuardedMessage(uint32_t capacity) : bytes_(capacity + kGuardSize), capacity_(capacity) { get(); }

gaze_message_t *GuardedMessage::get() noexcept {
   std::memset(bytes_.data(), kPattern, capacity_);
   std::memset(bytes_.data() + capacity_, kGuard, kGuardSize);
   // An empty string, so a plugin that reads the buffer before writing sees valid text.
   if (capacity_ > 0) bytes_[0] = '\0';
   message_ = {bytes_.data(), capacity_};
   return &message_;
}

std::string GuardedMessage::text() const {
   if (capacity_ == 0) return {};
   return std::string(bytes_.data(), strnlen(bytes_.data(), capacity_));
}

bool GuardedMessage::untouched() const noexcept {
   if (capacity_ > 0 && bytes_[0] != '\0') return false;
   for (size_t i = 1; i < capacity_; ++i)
      if (static_cast<unsigned char>(bytes_[i]) != kPattern) return false;
   return misuse().empty();
}

std::string GuardedMessage::misuse() const {
   for (size_t i = capacity_; i < bytes_.size(); ++i)
      if (static_cast<unsigned char>(bytes_[i]) != kGuard)
         return "wrote past the end of the message buffer (capacity " + std::to_string(capacity_) +
                " bytes including the NUL); truncate to message->capacity";
   if (capacity_ > 0 && strnlen(bytes_.data(), capacity_) == capacity_)
      return "left the message buffer without a NUL terminator within its capacity";
   return {};
}

} // namespace gaze::validator
