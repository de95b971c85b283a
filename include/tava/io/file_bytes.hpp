// Reading a whole input file into memory, with a size cap.
#pragma once

#include <cstddef>
#include <string>

namespace tava {

// The file's bytes. Throws InputError when it cannot be opened or read, is not a regular
// file, or is larger than `max_bytes` (which would exhaust memory before any check could run).
std::string read_file_bytes(const std::string& path, std::size_t max_bytes);

// The file name's extension in lower case, without the dot: "pcd" for "scan.PCD"; empty when
// there is none. Readers pick the format by it.
std::string file_extension(const std::string& path);

}  // namespace tava
