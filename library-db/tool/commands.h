// The commands of augur-library. Each takes the parsed arguments and returns an exit
// code; the shared helpers open the library and report errors the same way.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "augur/cli.h"
#include "augur/library/library.h"

namespace augur::library::tool {

struct Command {
  std::string_view name;
  std::string_view usage;  // after "augur-library NAME"
  std::string_view summary;
  std::vector<cli::Option> options;
  int (*run)(const cli::Arguments&);
};

// The store commands (init, list, show, ...) and the learning commands (analyze,
// learn, bootstrap).
std::vector<Command> StoreCommands();
std::vector<Command> LearningCommands();

// --db, else AUGUR_LIBRARY, else $XDG_DATA_HOME/augur/library.db, else
// ~/.local/share/augur/library.db.
std::string LibraryPath(const cli::Arguments& args);
// Opens the library of `args`; `create` also makes its folder.
Result<Library> OpenLibrary(const cli::Arguments& args, bool create);
// Opens the library of `args`, creating it (and its folder) when missing, and runs
// `write` on it. A library this command created is removed again when `write` fails,
// so a failed init, import, learn or bootstrap leaves no file behind.
Status WriteLibrary(const cli::Arguments& args, const std::function<Status(Library&)>& write);

int Fail(const Status& status);  // the exit code that fits the error, after one line on stderr
int Usage(const std::string& message);

}  // namespace augur::library::tool
