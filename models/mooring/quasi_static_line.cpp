#include "models/mooring/quasi_static_line.hpp"

#include <cmath>
#include <utility>

namespace floatdyn {

QuasiStaticLine::QuasiStaticLine(std::string name, CatenaryLine line, Vector3 anchor)
    : name_(std::move(name)), line_(line), anchor_(std::move(anchor)) {
  check_catenary_line(line_);
  if (!anchor_.allFinite()) throw CatenaryError("anchor of mooring line '" + name_ + "' is not finite");
}

CatenarySolution QuasiStaticLine::solve(const Vector3& fairlead) const {
  const Vector3 d = fairlead - anchor_;
  const double span = std::sqrt(d[0] * d[0] + d[1] * d[1]);
  const CatenarySolution* guess = last_solution_ ? &*last_solution_ : nullptr;
  try {
    last_solution_ = solve_catenary(line_, span, d[2], guess, SlackLine::piles);
  } catch (const CatenaryError& e) {
    throw CatenaryError("mooring line '" + name_ + "': " + e.what());
  }
  return *last_solution_;
}

}  // namespace floatdyn
