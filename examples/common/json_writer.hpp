#pragma once
// The example programs' --json output: conga::sim's JSON writer — objects, arrays, shortest
// round-trip numbers (NaN and ±∞ as null), strings, Eigen vectors and matrices as lists of rows —
// whose save() writes a temporary beside the target and renames it into place, so a failed write
// leaves an earlier file intact.
#include <conga/sim/json_writer.hpp>

namespace conga::examples {

using JsonWriter = conga::sim::JsonWriter;

}  // namespace conga::examples
