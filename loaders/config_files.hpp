#pragma once
// The files of a configuration directory, as one value: its top-level files
// and its experiments/ and controllers/ folders (links followed), by
// relative path. What a sweep cell copies and edits (experiment/
// sweep_config.hpp) and what an experiment directory records it was made
// from (experiment/experiment_identity.hpp): one reader, so the two agree
// on what "the configuration" is. Other folders (other profiles, sweeps)
// are not part of it.
#include <map>
#include <string>

namespace micro3d {

// Relative path -> contents.
using ConfigFiles = std::map<std::string, std::string>;

// InputError when `dir` is not a directory.
ConfigFiles read_config_files(const std::string& dir);

// Writes `files` under `dir` (created), each file atomically.
void write_config_files(const std::string& dir, const ConfigFiles& files);

// "fnv1a64:<16 hex digits>" of a file's text: enough to tell that a file
// changed (not a defence against anyone who wants a collision).
std::string config_digest(const std::string& text);

// The first path (in order) whose contents differ or that only one of the
// two has; "" when they are the same.
std::string first_difference(const ConfigFiles& a, const ConfigFiles& b);

}  // namespace micro3d
