// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: CrawlerLab developers
#include "firmware/sim/firmware_file.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <fstream>

namespace crawlerlab {
namespace firmware {

std::string notAnElf(const std::string& path) {
    struct stat status;
    if (::stat(path.c_str(), &status) != 0) return std::strerror(errno);
    if (S_ISDIR(status.st_mode)) return "is a folder, not a firmware image";
    if (!S_ISREG(status.st_mode)) return "is a device or a pipe, not a firmware image";
    char magic[4] = {};
    std::ifstream file(path, std::ios::binary);
    if (!file) return "cannot be opened";
    file.read(magic, sizeof magic);
    if (file.gcount() != 4 || magic[0] != 0x7f || std::memcmp(magic + 1, "ELF", 3) != 0)
        return status.st_size == 0 ? "is empty, not a firmware image" : "is not an ELF file (avr-gcc's .elf)";
    return std::string();
}

}  // namespace firmware
}  // namespace crawlerlab
