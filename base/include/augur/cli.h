// Command-line parsing shared by every Augur tool: `--name value`, `--name=value`,
// flags, repeatable options and positional arguments, with errors that name the
// offending argument and an option table that doubles as the --help text.
//
// Thread safety: plain values.
#pragma once

#include <algorithm>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "augur/status.h"

namespace augur::cli {

// Exit codes shared by the tools.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;   // the work itself failed (I/O, divergence, ...)
inline constexpr int kExitBadInput = 2;  // a wrong flag, value, name or file

struct Option {
  std::string_view name;        // without the leading "--"
  std::string_view value_name;  // empty: a flag that takes no value
  std::string_view help;
  bool repeatable = false;
};

class Arguments {
 public:
  // Parses argv[first..argc). Unknown options, missing values and repeated
  // non-repeatable options are errors.
  static Result<Arguments> Parse(std::span<const Option> options, int argc, const char* const* argv, int first) {
    Arguments args;
    bool options_end = false;  // after "--" everything is positional
    for (int i = first; i < argc; ++i) {
      std::string_view arg = argv[i];
      if (arg == "--" && !options_end) {
        options_end = true;
        continue;
      }
      if (options_end || !arg.starts_with("--")) {
        args.positional_.emplace_back(arg);
        continue;
      }
      std::string_view name = arg.substr(2);
      std::optional<std::string> value;
      if (const auto eq = name.find('='); eq != std::string_view::npos) {
        value = std::string(name.substr(eq + 1));
        name = name.substr(0, eq);
      }
      const auto spec = std::find_if(options.begin(), options.end(), [&](const Option& o) { return o.name == name; });
      if (spec == options.end())
        return Status::InvalidArgument("unknown option '--" + std::string(name) + "' (see --help)");
      if (spec->value_name.empty()) {
        if (value) return Status::InvalidArgument("--" + std::string(name) + " takes no value");
        value = "";
      } else if (!value) {
        if (i + 1 >= argc)
          return Status::InvalidArgument("--" + std::string(name) + " needs a value (" + std::string(spec->value_name) +
                                         ")");
        value = argv[++i];
      }
      auto& values = args.values_[std::string(name)];
      if (!values.empty() && !spec->repeatable)
        return Status::InvalidArgument("--" + std::string(name) + " is given more than once");
      values.push_back(*value);
    }
    return args;
  }

  bool Has(std::string_view name) const { return values_.count(std::string(name)) > 0; }
  std::optional<std::string> Value(std::string_view name) const {
    const auto it = values_.find(std::string(name));
    if (it == values_.end()) return std::nullopt;
    return it->second.back();
  }
  std::vector<std::string> Values(std::string_view name) const {
    const auto it = values_.find(std::string(name));
    return it == values_.end() ? std::vector<std::string>{} : it->second;
  }
  const std::vector<std::string>& positional() const { return positional_; }

 private:
  std::map<std::string, std::vector<std::string>> values_;
  std::vector<std::string> positional_;
};

// The option table as --help lines: "  --name VALUE   help".
inline std::string FormatOptions(std::span<const Option> options) {
  std::size_t width = 0;
  for (const auto& o : options) width = std::max(width, o.name.size() + o.value_name.size() + 1);
  std::string out;
  for (const auto& o : options) {
    std::string left = "--" + std::string(o.name);
    if (!o.value_name.empty()) left += " " + std::string(o.value_name);
    left.resize(width + 3, ' ');
    out += "  " + left + "  " + std::string(o.help) + (o.repeatable ? " (repeatable)" : "") + "\n";
  }
  return out;
}

}  // namespace augur::cli
