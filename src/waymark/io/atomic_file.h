#pragma once
// Writing a file so that readers never see half of it: the new content goes to a temporary
// file in the same folder, which replaces the target by one rename only once it is complete.
// A crash, a full disk or an exception while writing leaves the old file as it was.

#include <filesystem>
#include <functional>
#include <string_view>

namespace waymark {

// Calls `write` with the path of a fresh, empty temporary file beside `path` and, when `write`
// returns normally, flushes that file to disk and renames it over `path`. `write` may open the
// temporary by name as often as it likes (std::ofstream, cv::FileStorage, cv::imwrite, ...);
// the temporary's name ends with `path`'s file name, extensions included, so writers that pick
// a format from the extension pick the right one.
//
// If `write` throws, the temporary is removed, `path` is left untouched and the exception
// propagates unchanged. A folder that does not exist or cannot be written, or a rename that
// fails (e.g. `path` is a folder), throws IoError naming the path. The new file gets the usual
// permissions of a new file (0666 minus the umask).
void write_file_atomically(
    const std::filesystem::path& path,
    const std::function<void(const std::filesystem::path& temporary_path)>& write);

// Writes `contents` byte for byte (no newline conversion) to `path`, atomically as above.
void write_file_atomically(const std::filesystem::path& path, std::string_view contents);

}  // namespace waymark
