// Reader of a WAMIT .3 file: first-order wave excitation from the diffraction problem (WAMIT User Manual,
// §4.3 "Exciting forces", file format in §4.1).
//
// Rows "PER BETA I Mod(Xbar) Pha(Xbar) Re(Xbar) Im(Xbar)": PER the wave period (s), BETA the wave heading
// (deg, direction of travel from +x towards +y), I the mode 1-6, the modulus, the phase (deg) and the
// real and imaginary parts of the nondimensional load per unit wave amplitude, WAMIT's convention
// Re{A Xbar e^{i w t}} for a wave Re{A e^{i w t}} at the origin. Dimensional (Manual §4.3):
//     X_i = rho g L^m Xbar_i,   m = 2 for i = 1-3 (N/m), m = 3 for i = 4-6 (N m/m),
// L the length scale ULEN. The finite periods come in blocks, each shorter than the one before
// (frequencies increasing down the file); inside a period the headings ascend, and every period has the
// same headings. Modes WAMIT left out at a (period, heading) are 0. The modulus and phase must agree with
// the real and imaginary parts (|Mod e^{i Pha} - (Re + i Im)| <= 1e-4 Mod: both are printed to 7
// digits); the reader takes Re and Im. Rows at PER <= 0 (the zero- and infinite-period limits, which
// WAMIT may write) are skipped: the table serves between its finite frequencies.
#pragma once

#include <string>

#include "models/hydro/excitation_table.hpp"

namespace floatdyn {

// rho (kg/m^3), g (m/s^2), length (m) > 0, else std::invalid_argument. InputError with file and line for
// rows that are not the seven numbers above, modes outside 1-6, a period block not shorter than the one
// before, headings not ascending inside a period, a period whose headings differ from the first
// period's, a mode given twice, modulus/phase disagreeing with Re/Im, or a file with no finite period.
ExcitationTable read_wamit_3(const std::string& path, double rho, double g, double length);

// InputError "<path>: expected a wave heading within the table's headings [a, b] deg, got c deg" unless
// heading (rad) lies within the table's headings (a one-heading table: equal to it).
void require_heading_in_table(const ExcitationTable& table, double heading, const std::string& path);

}  // namespace floatdyn
