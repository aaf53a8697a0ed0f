// Text for the report's HTML pages.
#pragma once
#include <string>

namespace evovox::report {

// s with &, <, > and " written as entities, for element text and attribute values.
std::string html_escape(const std::string& s);

}  // namespace evovox::report
