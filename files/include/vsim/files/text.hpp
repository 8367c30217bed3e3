// Text that vsim echoes in its messages (values from the user's files and command line):
// escaped so that every error stays one printable line, whatever bytes the input holds.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace vsim::files {

/// `text` with control characters escaped (\n, \t, \r, \xNN), invalid UTF-8 bytes escaped as
/// \xNN (valid multi-byte sequences kept) and, beyond `max_length` bytes, cut with "...".
std::string escape_text(std::string_view text, std::size_t max_length = 200);

/// True when `v` is a finite double that is not subnormal (0 is fine): what every number
/// read from a file must be.
bool is_normal_number(double v);

/// What a reader expected when `text` was refused as a number: "a finite number" for 1e999 or
/// inf, "a number that is zero or at least 2.2e-308 in magnitude" for a subnormal one, else
/// "a number".
std::string number_expected(const std::string& text);

}  // namespace vsim::files

#include <filesystem>

namespace vsim::files {

/// The whole of a text file the user named, as `what` ("scenario file", "controller file"):
/// a FileError "PATH: cannot open the WHAT: REASON" when it does not exist, is a directory or
/// another non-plain file (a device would never end), or cannot be read.
std::string read_text_file(const std::filesystem::path& path, const std::string& what);

}  // namespace vsim::files
