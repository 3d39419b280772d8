#pragma once
// Lists the data files a test program makes its tests from. Test programs list their tests when
// ctest asks them, so listing must never fail: a missing folder gives no files, and the test
// program's own folder check (expect_data_folder) fails with a message saying what is missing.

#include <algorithm>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include <gtest/gtest.h>

namespace hf::test {

/// The regular files under `folder` whose names end in `extension` (".hf"), sorted by path;
/// with `recursive`, also those of its subfolders. Empty when the folder is missing or cannot be
/// read; never throws.
inline std::vector<std::filesystem::path> data_files(const std::filesystem::path& folder,
                                                     const std::string& extension,
                                                     bool recursive = false) {
    std::vector<std::filesystem::path> files;
    const auto collect = [&](auto it, std::error_code& error) {
        for (; !error && it != decltype(it)(); it.increment(error)) {
            std::error_code type_error;
            if (it->is_regular_file(type_error) && it->path().extension() == extension) {
                files.push_back(it->path());
            }
        }
    };
    std::error_code error;
    if (recursive) {
        collect(std::filesystem::recursive_directory_iterator(folder, error), error);
    } else {
        collect(std::filesystem::directory_iterator(folder, error), error);
    }
    std::sort(files.begin(), files.end());
    return files;
}

/// Fails the current test unless `folder` is a folder with at least one file ending in
/// `extension` (in a subfolder too, with `recursive`), naming the folder and what it should hold.
inline void expect_data_folder(const std::filesystem::path& folder, const std::string& extension,
                               const std::string& what, bool recursive = false) {
    std::error_code error;
    EXPECT_TRUE(std::filesystem::is_directory(folder, error))
        << "the data folder " << folder.string() << " (" << what
        << ") is missing: its tests cannot run";
    EXPECT_FALSE(data_files(folder, extension, recursive).empty())
        << "the data folder " << folder.string() << " (" << what << ") has no " << extension
        << " file";
}

} // namespace hf::test
