// Reading a whole text input file (a scenario, a sweep file, a route or result.json) with errors
// that say what went wrong: absent, a directory, unreadable. An ifstream opens a directory without
// complaint on Linux and reads nothing, so a directory given as a scenario used to be reported as
// "not valid JSON: unexpected end of input".
#pragma once

#include <string>
#include <string_view>

#include "auvplan/config.hpp"
#include "auvplan/expected.hpp"

namespace auvplan {

// The bytes of the file at `path`. `what` names the kind of file in the messages ("scenario file"):
// file_not_found "<what> not found"; file_unreadable "is a directory, not a <what>", "cannot open
// the <what>" or "cannot read the <what>"; the error's source is `path`.
Expected<std::string> read_text_file(const std::string& path, std::string_view what);

}  // namespace auvplan
