// libFuzzer entry point: arbitrary bytes into conga::urdf::load_chain_description_from_string.
//
// The loader may only ever return a chain that keeps the invariants its header documents, or
// throw LoadError. Anything else is a finding: another exception type escaping (libFuzzer reports
// the abort of an uncaught exception), a sanitizer report, a hang or a leak, or a returned chain
// that breaks an invariant (checked below, reported with __builtin_trap).
#include <conga/urdf.hpp>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

namespace {

using conga::urdf::BodyInertia;
using conga::urdf::ChainDescription;
using conga::urdf::LoadOptions;

void require(bool condition) {
  if (!condition) __builtin_trap();
}

void check_inertia(const BodyInertia& body) {
  require(std::isfinite(body.mass) && body.mass >= 0.0);
  require(body.com.allFinite() && body.inertia.allFinite());
  require((body.inertia - body.inertia.transpose()).cwiseAbs().maxCoeff() <=
          1e-12 * (1.0 + body.inertia.cwiseAbs().maxCoeff()));
}

void check_chain(const ChainDescription& chain) {
  require(chain.base.matrix().allFinite() && chain.tool.matrix().allFinite());
  check_inertia(chain.base_body);
  for (const auto& joint : chain.joints) {
    require(joint.origin.matrix().allFinite());
    require(joint.axis.allFinite() && std::abs(joint.axis.norm() - 1.0) < 1e-12);
    require(!std::isnan(joint.limits.lower) && !std::isnan(joint.limits.upper));
    require(joint.limits.lower <= joint.limits.upper);
    require(joint.limits.velocity >= 0.0 && joint.limits.effort >= 0.0);
    check_inertia(joint.body);
  }
  for (const auto& frame : chain.frames) {
    require(frame.offset.matrix().allFinite());
    require(frame.body >= -1 && frame.body < static_cast<int>(chain.dof()));
  }
  require(chain.find_frame(chain.tip_link) != nullptr);
  require(chain.find_frame(chain.root_link) != nullptr);
}

// Option sets that reach past "several leaves" on inputs grown from the seed corpus (our Panda and
// the test files), so that the walk, the locking and the merging get fuzzed too.
const std::vector<LoadOptions>& option_sets() {
  static const std::vector<LoadOptions> sets = [] {
    std::vector<LoadOptions> out(5);
    out[1].tip_link = "panda_hand_tcp";
    out[1].lock_joints = {{"panda_finger_joint1", 0.01}};
    out[2].root_link = "panda_link2";
    out[2].tip_link = "panda_link8";
    out[2].lock_joints = {{"panda_joint4", -1.0}};
    out[3].tip_link = "tool";
    out[3].exclude_links = {"flap"};
    out[4].tip_link = "carrier";
    out[4].lock_joints = {{"ballast_pivot", 0.3}};
    return out;
  }();
  return sets;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  for (const LoadOptions& options : option_sets()) {
    try {
      check_chain(conga::urdf::load_chain_description_from_string(text, options, "<fuzz>"));
    } catch (const conga::urdf::LoadError& error) {
      require(error.source() == "<fuzz>" && !error.element().empty());
    }
  }
  return 0;
}
