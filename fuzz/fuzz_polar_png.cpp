// Oxford polar radar images: the PNG reader (readPolarPng, through OpenCV, from a scratch file)
// and the image decoder behind it (decodePolarImage) on the same bytes read as a raw image whose
// width comes from the first byte. OpenCV's own PNG code is not instrumented (Debian's build);
// what is tested is that rslam's handling of whatever it returns is safe.
#include <rslam/oxford/polar_png.hpp>

#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>

#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  rslam::oxford::PolarFormat format;
  try {
    const std::string& path = rslam::fuzz::writeScratch(".png", data, size);
    (void)rslam::oxford::readPolarPng(path, format);
  } catch (const std::exception&) {}
  if (size < 2) return 0;
  // Raw image: byte 0 picks the width (small, so that several rows fit), byte 1 the encoder size
  // (as a power of two up to 2^16: the range validate() accepts) and the direction.
  const int width = 1 + data[0];
  format.encoder_size = 1 << (data[1] % 17);
  format.counter_clockwise = data[1] & 0x80;
  const std::uint8_t* pixels = data + 2;
  const int rows = static_cast<int>((size - 2) / static_cast<std::size_t>(width));
  try {
    const auto decoded = rslam::oxford::decodePolarImage(pixels, rows, width, 1000, format, "fuzz");
    // What the decoder returns must encode again: the writer sink re-encodes scans.
    (void)rslam::oxford::encodePolarImage(decoded.scan, format);
  } catch (const std::exception&) {}
  return 0;
}
