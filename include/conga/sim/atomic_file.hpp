#pragma once
/// Whole-file writes that either complete or leave the old file alone: conga's one atomic writer
/// (conga/common/atomic_file.hpp) under the names the sim module has always used. Off the control
/// path (it allocates and may block on the disk).
#include "conga/common/atomic_file.hpp"

namespace conga::sim {

using conga::FileWriteError;
using conga::write_file_atomically;

}  // namespace conga::sim
