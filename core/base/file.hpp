#pragma once
// Reading the files a user names (scripts, includes, knot tables, code files) with a
// bound, so that no input can make knotbench allocate without limit.

#include <cstddef>
#include <string>

#include "core/base/result.hpp"

namespace knot::core {

// The whole of `path`, at most `limit` bytes: a regular file, or a stream such as
// standard input or a FIFO, read up to the limit. Input errors (exit 2): a folder, a
// file larger than the limit, one that cannot be opened or read.
Result<std::string> readBoundedFile(const std::string& path, std::size_t limit);

}  // namespace knot::core
