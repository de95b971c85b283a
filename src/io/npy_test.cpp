#include "tava/io/npy.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tava/core/error.hpp"

namespace tava {
namespace {

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("tava_npy_test_" + name)).string();
}

TEST(Npy, FloatRoundTripKeepsShapeAndValues) {
  const std::vector<float> values = {0.0f, 1.5f, -2.25f, 3.0f, 1e-7f, 42.0f};
  const std::string path = temp_path("floats.npy");
  write_npy(path, values, {1, 2, 3});
  const NpyArray array = read_npy(path);
  EXPECT_EQ(array.dtype, "<f4");
  EXPECT_EQ(array.shape, (std::vector<std::size_t>{1, 2, 3}));
  EXPECT_EQ(array.floats, values);
}

TEST(Npy, HeaderIsPaddedToSixtyFourBytes) {
  const std::string path = temp_path("pad.npy");
  write_npy(path, std::vector<std::uint8_t>{1, 0, 1}, {3});
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t header_length =
      static_cast<unsigned char>(bytes[8]) | (static_cast<unsigned char>(bytes[9]) << 8);
  EXPECT_EQ((10 + header_length) % 64, 0U);
  EXPECT_NE(bytes.find("'shape': (3,)"), std::string::npos);  // a 1-tuple needs its comma
  EXPECT_EQ(read_npy(path).bytes, (std::vector<std::uint8_t>{1, 0, 1}));
}

TEST(Npy, ShapeMismatchIsRefused) {
  EXPECT_THROW(write_npy(temp_path("bad.npy"), std::vector<float>{1, 2, 3}, {2, 2}),
               std::runtime_error);
}

TEST(Npy, DamagedFilesAreInputErrors) {
  const std::string path = temp_path("damaged.npy");
  write_npy(path, std::vector<float>(24, 1.0f), {2, 3, 4});
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (std::size_t length = 0; length < bytes.size(); ++length) {
    const std::string truncated = temp_path("truncated.npy");
    std::ofstream(truncated, std::ios::binary).write(bytes.data(), static_cast<long>(length));
    EXPECT_THROW(read_npy(truncated), InputError) << "prefix of " << length << " bytes";
  }
  EXPECT_THROW(read_npy(temp_path("does-not-exist.npy")), InputError);
}

}  // namespace
}  // namespace tava
