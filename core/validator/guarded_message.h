#pragma once
/// @file guarded_message.h
/// @brief A gaze_message_t with guard bytes around it, to see a plugin write past its capacity,
/// forget the NUL, or write on success.

#include <gaze/status.h>

#include <cstdint>
#include <string>
#include <vector>

namespace gaze::validator {

/// @brief A caller-owned message buffer of `capacity` bytes followed by guard bytes.
class GuardedMessage {
public:
   explicit GuardedMessage(uint32_t capacity = 1024);

   /// @brief Refills the buffer with its pattern and returns it for one call.
   gaze_message_t *get() noexcept;

   /// @brief What the plugin wrote, bounded by the capacity.
   std::string text() const;

   /// @brief Whether the plugin did not touch the buffer (the rule for a call that succeeds).
   bool untouched() const noexcept;

   /// @brief Empty, or what is wrong with how the plugin filled the buffer after a failing call
   /// (bytes past the capacity, no NUL terminator within it).
   std::string misuse() const;

private:
   static constexpr unsigned char kPattern = 0x5a;
   static constexpr unsigned char kGuard = 0xa5;
   static constexpr size_t kGuardSize = 64;
   std::vector<char> bytes_;
   uint32_t capacity_;
   gaze_message_t message_{};
};

} // namespace gaze::validator
