#include "tava/io/file_bytes.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <system_error>

#include "tava/core/error.hpp"

namespace tava {
namespace {

[[noreturn]] void fail_too_large(const std::string& path, std::size_t max_bytes) {
  throw InputError(path, "file is larger than " + std::to_string(max_bytes) +
                             " bytes, the most this reader loads");
}

}  // namespace

std::string read_file_bytes(const std::string& path, std::size_t max_bytes) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) {
    throw InputError(path, error ? "cannot open: " + error.message()
                                 : std::string("cannot open: not a regular file"));
  }
  const std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"),
                                                             &std::fclose);
  if (!file) {
    throw InputError(path, std::string("cannot open: ") + std::strerror(errno));
  }
  std::string bytes;
  const std::uintmax_t size_on_disk = std::filesystem::file_size(path, error);
  if (!error && size_on_disk > max_bytes) {
    fail_too_large(path, max_bytes);
  }
  if (!error) {
    bytes.reserve(static_cast<std::size_t>(size_on_disk));
  }
  // Read in chunks rather than trusting the size on disk, which may change underneath.
  char chunk[1 << 16];
  while (true) {
    const std::size_t got = std::fread(chunk, 1, sizeof chunk, file.get());
    if (got > max_bytes - bytes.size()) {
      fail_too_large(path, max_bytes);
    }
    bytes.append(chunk, got);
    if (got < sizeof chunk) {
      break;
    }
  }
  if (std::ferror(file.get()) != 0) {
    throw InputError(path, std::string("read failed: ") + std::strerror(errno));
  }
  return bytes;
}

std::string file_extension(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  if (!extension.empty()) {
    extension.erase(0, 1);
  }
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

}  // namespace tava
