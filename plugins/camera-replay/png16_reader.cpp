// libpng reports errors by calling our error function, which must not return: it long-jumps back
// to the setjmp of the one function that made the libpng call. The C++ rules for that: no object
// with a non-trivial destructor may live in a frame the jump crosses, and no C++ exception may
// cross libpng's C frames. So every libpng call sits in a small function (read_header,
// read_rows) whose locals are plain data; it returns false after a jump, with libpng's message
// in ReadState, and the C++ caller, which owns the buffers and the png structs, throws.
#include "plugins/camera-replay/png16_reader.h"

#include <gaze/sdk/plugin.hpp>

#include <png.h>

#include <csetjmp>
#include <cstdio>
#include <cstring>

namespace gaze::camera_replay {

namespace {

/// What libpng's callbacks reach through png_get_error_ptr / png_get_io_ptr: plain data only.
struct ReadState {
   const unsigned char *data;
   std::size_t size;
   std::size_t offset;
   char message[256];
   std::jmp_buf jump;
};

extern "C" void on_png_error(png_structp png, png_const_charp text) {
   auto *state = static_cast<ReadState *>(png_get_error_ptr(png));
   std::snprintf(state->message, sizeof state->message, "%s", text ? text : "libpng error");
   std::longjmp(state->jump, 1);
}

extern "C" void on_png_warning(png_structp, png_const_charp) {}

extern "C" void on_png_read(png_structp png, png_bytep out, png_size_t length) {
   auto *state = static_cast<ReadState *>(png_get_io_ptr(png));
   if (length > state->size - state->offset) {
      std::snprintf(state->message, sizeof state->message,
                    "truncated: the file ends at byte %zu, libpng needs %zu more bytes", state->size,
                    static_cast<std::size_t>(length - (state->size - state->offset)));
      std::longjmp(state->jump, 1);
   }
   std::memcpy(out, state->data + state->offset, length);
   state->offset += length;
}

struct Header {
   png_uint_32 width, height;
   int bit_depth, colour_type, interlace;
};

bool read_header(ReadState *state, png_structp png, png_infop info, std::uint32_t max_side, Header *header) {
   if (setjmp(state->jump)) return false;
   png_set_user_limits(png, max_side, max_side);
   png_set_read_fn(png, state, &on_png_read);
   png_read_info(png, info);
   png_get_IHDR(png, info, &header->width, &header->height, &header->bit_depth, &header->colour_type,
                &header->interlace, nullptr, nullptr);
   return true;
}

bool read_rows(ReadState *state, png_structp png, png_infop info, png_bytepp rows) {
   if (setjmp(state->jump)) return false;
   png_set_interlace_handling(png);
   png_read_update_info(png, info);
   png_read_image(png, rows);
   png_read_end(png, nullptr);
   return true;
}

const char *colour_type_name(int type) {
   switch (type) {
   case PNG_COLOR_TYPE_GRAY: return "greyscale";
   case PNG_COLOR_TYPE_GRAY_ALPHA: return "greyscale with alpha";
   case PNG_COLOR_TYPE_PALETTE: return "palette";
   case PNG_COLOR_TYPE_RGB: return "RGB";
   case PNG_COLOR_TYPE_RGB_ALPHA: return "RGB with alpha";
   default: return "unknown";
   }
}

/// Owns the libpng structs for the C++ side.
class PngReader {
public:
   explicit PngReader(ReadState *state) {
      png_ = png_create_read_struct(PNG_LIBPNG_VER_STRING, state, &on_png_error, &on_png_warning);
      if (png_) info_ = png_create_info_struct(png_);
   }
   ~PngReader() { png_destroy_read_struct(png_ ? &png_ : nullptr, info_ ? &info_ : nullptr, nullptr); }
   PngReader(const PngReader &) = delete;
   PngReader &operator=(const PngReader &) = delete;
   png_structp png() const { return png_; }
   png_infop info() const { return info_; }

private:
   png_structp png_ = nullptr;
   png_infop info_ = nullptr;
};

} // namespace

Grey16Image decode_grey16_png(std::string_view bytes, const std::string &name, std::uint32_t max_side) {
   using gaze::sdk::Error;
   const auto refuse = [&](const std::string &problem) { throw Error(GAZE_ERROR_IO, name + ": " + problem); };
   if (bytes.size() < 8 || png_sig_cmp(reinterpret_cast<png_const_bytep>(bytes.data()), 0, 8) != 0)
      refuse(bytes.empty() ? "empty file, expected a PNG" : "not a PNG file (bad signature)");
   ReadState state{};
   state.data = reinterpret_cast<const unsigned char *>(bytes.data());
   state.size = bytes.size();
   const PngReader reader(&state);
   if (!reader.png() || !reader.info()) throw Error(GAZE_ERROR_OUT_OF_MEMORY, name + ": libpng could not allocate its reader");
   Header header{};
   if (!read_header(&state, reader.png(), reader.info(), max_side, &header)) refuse(state.message);
   if (header.bit_depth != 16 || header.colour_type != PNG_COLOR_TYPE_GRAY)
      refuse("bit depth " + std::to_string(header.bit_depth) + ", colour type " + colour_type_name(header.colour_type) +
             ": a depth image must be 16-bit greyscale");
   Grey16Image image;
   image.width = header.width;
   image.height = header.height;
   std::vector<unsigned char> raw(static_cast<std::size_t>(header.width) * header.height * 2);
   std::vector<png_bytep> rows(header.height);
   for (png_uint_32 r = 0; r < header.height; ++r) rows[r] = raw.data() + static_cast<std::size_t>(r) * header.width * 2;
   if (!read_rows(&state, reader.png(), reader.info(), rows.data())) refuse(state.message);
   // PNG stores 16-bit samples big-endian.
   image.pixels.resize(static_cast<std::size_t>(header.width) * header.height);
   for (std::size_t i = 0; i < image.pixels.size(); ++i)
      image.pixels[i] = static_cast<std::uint16_t>((raw[2 * i] << 8) | raw[2 * i + 1]);
   return image;
}

} // namespace gaze::camera_replay
