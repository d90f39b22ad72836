// floatdyn catenary: one elastic catenary line between an anchor on the seabed and a fairlead
// (models/mooring/catenary.hpp), from its options alone; the Python module's catenary() reads the same options.
#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "src/cli/command_support.hpp"
#include "src/cli/report_json.hpp"
#include "src/io/input_error.hpp"

namespace floatdyn::cli {

CatenaryRequest catenary_request(Arguments& args) {
  CatenaryRequest r;
  r.span = args.number("--span", "horizontal anchor-to-fairlead distance, m");
  r.height = args.number("--height", "fairlead height above the anchor, m");
  r.line.length = args.positive("--length", "unstretched length, m");
  r.line.axial_stiffness = args.positive("--ea", "axial stiffness EA, N");
  r.line.weight = args.positive("--weight", "weight per unit length in water, N/m");
  r.line.seabed_friction = args.has("--cb") ? args.non_negative("--cb", "seabed friction coefficient") : 0.0;
  return r;
}

CatenarySolution solve_catenary_request(const CatenaryRequest& r) {
  if (r.span < 0.0) throw InputError("command line", "--span", "expected a non-negative distance (m)");
  if (r.height <= 0.0) throw InputError("command line", "--height", "expected a positive height (m)");
  try {
    return solve_catenary(r.line, r.span, r.height);
  } catch (const CatenaryError& e) {
    throw InputError("command line", "--length", e.what());
  }
}

int command_catenary(Arguments& args) {
  const CatenaryRequest request = catenary_request(args);
  const bool json = args.flag("--json");
  args.finish();
  const CatenarySolution s = solve_catenary_request(request);
  if (json) {
    std::cout << catenary_json(s) << "\n";
    return exit_ok;
  }
  std::ostringstream out;
  out << std::fixed << std::setprecision(1);
  out << "fairlead: H " << s.fairlead_h / 1e3 << " kN, V " << s.fairlead_v / 1e3 << " kN, tension "
      << std::hypot(s.fairlead_h, s.fairlead_v) / 1e3 << " kN\n";
  out << "anchor:   H " << s.anchor_h / 1e3 << " kN, V " << s.anchor_v / 1e3 << " kN\n";
  out << std::setprecision(2) << "on the seabed: " << s.seabed_length << " m\n";
  std::cout << out.str();
  return exit_ok;
}

}  // namespace floatdyn::cli
