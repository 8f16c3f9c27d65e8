// vedute-capture --assemble DIR --out FILE: finishes a sharded job once
// every shard is done. The job's description (DIR/.vedute-manifest/
// job.json, written by every shard) says what kind of job it was; each
// kind has its own assembler below one small dispatch.
#pragma once

#include <string>

namespace vedute::capture {

// out: a sequence's video (required); a poster's image (empty: the
// poster's own --out). Throws vedute::Error (one line) when DIR holds no job, an item of the job
// is missing or incomplete (naming them), or the output cannot be written.
int assemble(const std::string& dir, const std::string& out, bool quiet);

}  // namespace vedute::capture
