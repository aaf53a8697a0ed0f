// Parsing untrusted TOML (configs, scenario files, --set values) with its nesting bounded
// (base/nesting.h). toml++ bounds arrays and inline tables (256 levels) but not a dotted key:
// `a.a.a...= 1` of 100,000 parts builds 100,000 nested tables, whose parse and destructor recurse
// once per level. The text is scanned before parsing, the table checked after it.
#pragma once
#include <string>
#include <string_view>

#include <toml++/toml.h>

namespace evovox {

// toml::parse(text, source), throwing InputError "SOURCE: nested deeper than 64 levels (at line
// N)" past kMaxNesting levels (brackets and dotted-key parts); toml::parse_error as toml::parse.
toml::table parse_toml(std::string_view text, const std::string& source);

}  // namespace evovox
