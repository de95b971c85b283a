#include "tava/io/npy.hpp"

#include <bit>
#include <cstring>
#include <fstream>
#include <iterator>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include "tava/core/error.hpp"

namespace tava {
namespace {

static_assert(std::endian::native == std::endian::little, "NPY output assumes little-endian");

constexpr char kMagic[] = "\x93NUMPY";
constexpr std::size_t kMagicLength = 6;
constexpr std::size_t kMaxHeaderLength = 4096;

std::size_t element_count(const std::vector<std::size_t>& shape) {
  return std::accumulate(shape.begin(), shape.end(), std::size_t{1}, std::multiplies<>());
}

std::string header_text(const std::string& dtype, const std::vector<std::size_t>& shape) {
  std::ostringstream dict;
  dict << "{'descr': '" << dtype << "', 'fortran_order': False, 'shape': (";
  for (std::size_t axis = 0; axis < shape.size(); ++axis) {
    dict << shape[axis] << (shape.size() == 1 || axis + 1 < shape.size() ? "," : "");
    if (axis + 1 < shape.size()) dict << ' ';
  }
  dict << "), }";
  std::string header = dict.str();
  // Magic (6) + version (2) + length (2) + header + '\n' is padded to a multiple of 64.
  const std::size_t unpadded = kMagicLength + 4 + header.size() + 1;
  header.append((64 - unpadded % 64) % 64, ' ');
  header.push_back('\n');
  return header;
}

void write_array(const std::string& path, const char* data, std::size_t byte_count,
                 std::size_t count, const std::string& dtype,
                 const std::vector<std::size_t>& shape) {
  if (element_count(shape) != count) {
    throw std::runtime_error(path + ": shape does not match the data's length");
  }
  const std::string header = header_text(dtype, shape);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) {
    throw std::runtime_error(path + ": cannot open for writing");
  }
  out.write(kMagic, kMagicLength);
  const char version[2] = {1, 0};
  out.write(version, 2);
  const auto length = static_cast<std::uint16_t>(header.size());
  const char length_bytes[2] = {static_cast<char>(length & 0xFF), static_cast<char>(length >> 8)};
  out.write(length_bytes, 2);
  out.write(header.data(), static_cast<std::streamsize>(header.size()));
  out.write(data, static_cast<std::streamsize>(byte_count));
  if (!out) {
    throw std::runtime_error(path + ": write failed");
  }
}

std::string dict_value(const std::string& header, const std::string& key, const std::string& path) {
  const std::size_t at = header.find("'" + key + "'");
  if (at == std::string::npos) {
    throw InputError(path, "NPY header lacks '" + key + "'");
  }
  const std::size_t colon = header.find(':', at);
  if (colon == std::string::npos) {
    throw InputError(path, "NPY header is malformed near '" + key + "'");
  }
  return header.substr(colon + 1);
}

std::vector<std::size_t> parse_shape(const std::string& text, const std::string& path) {
  const std::size_t open = text.find('(');
  const std::size_t close = text.find(')');
  if (open == std::string::npos || close == std::string::npos || close < open) {
    throw InputError(path, "NPY header has a malformed shape");
  }
  std::vector<std::size_t> shape;
  std::string inner = text.substr(open + 1, close - open - 1);
  std::stringstream items(inner);
  std::string item;
  while (std::getline(items, item, ',')) {
    const std::size_t first = item.find_first_not_of(' ');
    if (first == std::string::npos) continue;
    std::size_t value = 0;
    try {
      std::size_t used = 0;
      value = std::stoull(item.substr(first), &used);
    } catch (const std::exception&) {
      throw InputError(path, "NPY header has a non-numeric shape entry '" + item + "'");
    }
    shape.push_back(value);
  }
  return shape;
}

}  // namespace

void write_npy(const std::string& path, const std::vector<float>& data,
               const std::vector<std::size_t>& shape) {
  write_array(path, reinterpret_cast<const char*>(data.data()), data.size() * sizeof(float),
              data.size(), "<f4", shape);
}

void write_npy(const std::string& path, const std::vector<std::uint8_t>& data,
               const std::vector<std::size_t>& shape) {
  write_array(path, reinterpret_cast<const char*>(data.data()), data.size(), data.size(), "|u1",
              shape);
}

NpyArray read_npy(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(path, "cannot open");
  }
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.size() < kMagicLength + 4 || bytes.compare(0, kMagicLength, kMagic) != 0) {
    throw InputError(path, "not an NPY file");
  }
  if (bytes[6] != 1) {
    throw InputError(path, "only NPY format version 1 is supported");
  }
  const std::size_t header_length =
      static_cast<unsigned char>(bytes[8]) |
      (static_cast<std::size_t>(static_cast<unsigned char>(bytes[9])) << 8);
  const std::size_t data_start = kMagicLength + 4 + header_length;
  if (header_length > kMaxHeaderLength || data_start > bytes.size()) {
    throw InputError(path, "NPY header is truncated");
  }
  const std::string header = bytes.substr(kMagicLength + 4, header_length);
  NpyArray array;
  const std::string descr = dict_value(header, "descr", path);
  if (descr.find("'<f4'") != std::string::npos) {
    array.dtype = "<f4";
  } else if (descr.find("'|u1'") != std::string::npos) {
    array.dtype = "|u1";
  } else {
    throw InputError(path, "NPY dtype must be <f4 or |u1");
  }
  if (dict_value(header, "fortran_order", path).find("False") != 1) {
    throw InputError(path, "NPY array must be in C order");
  }
  array.shape = parse_shape(dict_value(header, "shape", path), path);
  const std::size_t count = element_count(array.shape);
  const std::size_t element_size = array.dtype == "<f4" ? sizeof(float) : 1;
  if (count > (bytes.size() - data_start) / element_size ||
      bytes.size() - data_start != count * element_size) {
    throw InputError(path, "NPY data length does not match the shape");
  }
  if (array.dtype == "<f4") {
    array.floats.resize(count);
    std::memcpy(array.floats.data(), bytes.data() + data_start, count * sizeof(float));
  } else {
    array.bytes.assign(bytes.begin() + static_cast<std::ptrdiff_t>(data_start), bytes.end());
  }
  return array;
}

}  // namespace tava
