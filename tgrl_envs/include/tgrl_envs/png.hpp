// Minimal PNG output for rendered frames (libpng).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace tgrl::envs {

/// Writes a row-major RGB8 image (3 bytes per pixel, width * height * 3 bytes) to `path`.
/// Throws std::runtime_error naming the path if the sizes do not match or writing fails.
void write_png_rgb8(const std::string& path, const std::vector<uint8_t>& rgb, int width,
                    int height);

/// Scales a row-major RGB8 image up by the integer factor k >= 1 (nearest neighbour).
/// Throws std::invalid_argument for k < 1 or a size mismatch.
std::vector<uint8_t> upscale_rgb8(const std::vector<uint8_t>& rgb, int width, int height, int k);

}  // namespace tgrl::envs
