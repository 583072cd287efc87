// Writing a file so that readers only ever see the old or the complete new contents: the data
// go to a temporary file in the same directory, which is flushed and renamed into place. Used
// for scenes, images, stats and results, so an interrupted run never leaves a truncated file.
#pragma once

#include <filesystem>
#include <string_view>

namespace cb {

// Throws InputError naming the path when the directory is not writable or the disk is full.
void write_file_atomically(const std::filesystem::path& path, std::string_view data);

}  // namespace cb
