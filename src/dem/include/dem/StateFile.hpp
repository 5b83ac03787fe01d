// Whether a file is a whole DEM state (World::writeState), without a World to read it into: the
// restart checks use it to tell a complete time folder from one whose write was cut short.
#pragma once

#include <string>

namespace dem {

// True if fileName starts and ends with the state file's marker (a truncated file lacks the end).
bool stateFileIsComplete(const std::string& fileName);

}  // namespace dem
