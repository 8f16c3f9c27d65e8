// The job key of a sharded capture: a string that changes whenever
// anything that changes the pixels changes, so that a frame or tile
// rendered under other options is never taken as complete
// (cli::WorkManifest). Built from the command line itself, not from a list
// of fields: an option added later is part of the key without anyone
// remembering to add it (a new option can only cause a re-render, never a
// stale frame).
#pragma once

#include <set>
#include <string>

namespace vedute::capture {

// The options given (--name value pairs, sorted by name so that their
// order does not matter; "--a=b" as "--a b"), less those in `ignored`
// (names without "--": where the output goes, how many shards, what is
// printed), plus what the files named by --camera-path, --style and
// --model hold: the camera path's and a style file's bytes hashed, a model's
// file name (not its folder), size and modification time (hashing a city model on every shard
// start would cost seconds).
std::string jobKeyOf(int argc, const char* const* argv, const std::set<std::string>& ignored);

// The options that never change a sequence's or poster's pixels.
const std::set<std::string>& outputOnlyOptions();

}  // namespace vedute::capture
