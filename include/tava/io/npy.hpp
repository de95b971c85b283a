// NPY arrays (NumPy format 1.0): the bulk output format for fields.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace tava {

// Writes a C-order array of the given shape; throws std::runtime_error when the file cannot
// be written or the shape does not match the data.
void write_npy(const std::string& path, const std::vector<float>& data,
               const std::vector<std::size_t>& shape);
void write_npy(const std::string& path, const std::vector<std::uint8_t>& data,
               const std::vector<std::size_t>& shape);

// An array read back from an NPY file (little-endian float32 or uint8 only).
struct NpyArray {
  std::string dtype;  // "<f4" or "|u1"
  std::vector<std::size_t> shape;
  std::vector<float> floats;        // when dtype is "<f4"
  std::vector<std::uint8_t> bytes;  // when dtype is "|u1"
};

// Reads what write_npy writes; throws InputError on anything else or a damaged file.
NpyArray read_npy(const std::string& path);

}  // namespace tava
