// augur-library: curate the mask library (models, priority rules, exchange files) and
// learn its models from recordings or from the plant.
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <iostream>

#include "augur/atomic_file.h"
#include "augur/printable.h"
#include "commands.h"

namespace augur::library::tool {
namespace {

constexpr std::string_view kUsage = R"(augur-library: the mask library of Augur

usage: augur-library COMMAND [arguments] [--db FILE]

)";

constexpr std::string_view kFooter = R"(
Every command takes --db FILE; without it the library is $AUGUR_LIBRARY, else
$XDG_DATA_HOME/augur/library.db, else ~/.local/share/augur/library.db.
`augur-library COMMAND --help` lists the options of a command.
Exit codes: 0 done, 1 the work failed, 2 bad input (a wrong flag, name or file).
)";

std::vector<Command> AllCommands() {
  std::vector<Command> all = StoreCommands();
  for (auto& command : LearningCommands()) all.push_back(std::move(command));
  return all;
}

int Main(int argc, char** argv) {
  const std::string_view first = argc > 1 ? argv[1] : "";
  const auto commands = AllCommands();
  if (first.empty() || first == "--help" || first == "-h" || first == "help") {
    std::cout << kUsage << "commands:\n";
    for (const auto& c : commands) {
      std::string name(c.name);
      name.resize(12, ' ');
      std::cout << "  " << name << c.summary << "\n";
    }
    std::cout << kFooter;
    return first.empty() ? cli::kExitBadInput : cli::kExitOk;
  }
  if (first == "--version") {
    std::cout << "augur-library 0.1.0\n";
    return cli::kExitOk;
  }
  for (const auto& command : commands) {
    if (command.name != first) continue;
    std::vector<cli::Option> options = command.options;
    options.push_back({"db", "FILE", "the library file"});
    options.push_back({"help", "", "show this help"});
    auto args = cli::Arguments::Parse(options, argc, argv, 2);
    if (!args.ok()) return Usage(std::string(command.name) + ": " + args.status().message());
    if (args->Has("help")) {
      std::cout << "usage: augur-library " << command.name << " " << command.usage << "\n"
                << command.summary << "\n\noptions:\n"
                << cli::FormatOptions(options);
      return cli::kExitOk;
    }
    const int code = command.run(*args);
    if (Status s = FlushStandardOutput(); !s.ok() && code == cli::kExitOk) return Fail(s);
    return code;
  }
  return Usage("unknown command '" + std::string(first) + "' (see augur-library --help)");
}

}  // namespace

std::string LibraryPath(const cli::Arguments& args) {
  if (auto db = args.Value("db")) return *db;
  if (const char* env = std::getenv("AUGUR_LIBRARY"); env && *env) return env;
  if (const char* xdg = std::getenv("XDG_DATA_HOME"); xdg && *xdg) return std::string(xdg) + "/augur/library.db";
  const char* home = std::getenv("HOME");
  return std::string(home && *home ? home : ".") + "/.local/share/augur/library.db";
}

Result<Library> OpenLibrary(const cli::Arguments& args, bool create) {
  const std::string path = LibraryPath(args);
  if (create) {
    std::error_code error;
    const auto folder = std::filesystem::path(path).parent_path();
    if (!folder.empty()) std::filesystem::create_directories(folder, error);
  } else if (!std::filesystem::exists(path)) {
    return Status::NotFound("no library at '" + path + "' (create one with augur-library init)");
  }
  return Library::Open(path, create);
}

Status WriteLibrary(const cli::Arguments& args, const std::function<Status(Library&)>& write) {
  AUGUR_ASSIGN_OR_RETURN(auto library, OpenLibrary(args, /*create=*/true));
  if (Status s = write(library); !s.ok()) {
    Library::Discard(std::move(library));
    return s;
  }
  return Status::Ok();
}

// Errors quote what they refuse (a name, a line of an imported file): shown Printable.
int Fail(const Status& status) {
  std::cerr << "augur-library: " << Printable(status.message()) << "\n";
  switch (status.code()) {
    case ErrorCode::kInvalidArgument:
    case ErrorCode::kNotFound:
    case ErrorCode::kFailedPrecondition:
    case ErrorCode::kDataLoss: return cli::kExitBadInput;
    default: return cli::kExitFailure;
  }
}

int Usage(const std::string& message) {
  std::cerr << "augur-library: " << Printable(message) << "\n";
  return cli::kExitBadInput;
}

}  // namespace augur::library::tool

int main(int argc, char** argv) {
  try {
    return augur::library::tool::Main(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "augur-library: internal error: " << e.what() << "\n";
    return augur::cli::kExitFailure;
  }
}
