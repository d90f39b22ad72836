// floatdyn spectrum RESULT.h5: Welch power spectral densities (models/waves/welch_psd.hpp) of a run's wave
// elevation, platform motions and fairlead tensions, their summaries (src/analysis/spectral_summary.hpp), and
// with --band F1,F2 the same figures inside that band, with the response per unit wave at the band's peak,
// |H| = sqrt(S_x / S_eta) at that bin (signal units per m), an estimate of the transfer function there.
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "floatdyn_version.hpp"
#include "models/waves/welch_psd.hpp"
#include "src/analysis/spectral_summary.hpp"
#include "src/cli/command_support.hpp"
#include "src/cli/json.hpp"
#include "src/cli/output_path.hpp"
#include "src/io/hdf5_file.hpp"
#include "src/io/input_error.hpp"
#include "src/io/result_file.hpp"
#include "src/system/coupled_system.hpp"

namespace floatdyn::cli {
namespace {

struct NamedSignal {
  std::string name;
  std::string units;  // of the signal
  std::vector<double> values;
};

// The signals of a result file: wave elevation, the six platform coordinates, every line's fairlead tension.
std::vector<NamedSignal> result_signals(const std::string& file) {
  std::vector<NamedSignal> out;
  out.push_back({"wave_elevation", "m", read_dataset(file, "waves/elevation")});
  std::vector<hsize_t> dims;
  const std::vector<double> position = read_dataset(file, "platform/position", &dims);
  const size_t rows = dims.at(0);
  for (int i = 0; i < body_dofs; ++i) {
    NamedSignal s{CoupledSystem::coordinate_label(i), i < 3 ? "m" : "rad", {}};
    for (size_t r = 0; r < rows; ++r) s.values.push_back(position[r * 6 + static_cast<size_t>(i)]);
    out.push_back(std::move(s));
  }
  for (const std::string& line : group_members(file, "mooring"))
    out.push_back({line + "_tension", "N", read_dataset(file, "mooring/" + line + "/fairlead_tension")});
  return out;
}

struct Band {
  bool given = false;
  double f1 = 0.0, f2 = 0.0;  // Hz
};

Band band_option(Arguments& args) {
  Band band;
  if (!args.has("--band")) return band;
  const std::string text = args.option("--band", "");
  std::vector<double> ends;
  try {
    ends = parse_list(text, "--band");
  } catch (const InputError&) {
    ends.clear();
  }
  if (ends.size() != 2 || !(ends[1] > ends[0]))
    throw InputError("command line", "--band", "expected two frequencies F1,F2 in Hz with 0 < F1 < F2, got \"" + text + "\"");
  band.given = true;
  band.f1 = ends[0];
  band.f2 = ends[1];
  return band;
}

// sqrt(S_x / S_eta) at bin k, or 0 where the wave has no energy.
double response_per_wave(const PowerSpectrum& signal, const PowerSpectrum& wave, std::size_t k) {
  return wave.density[k] > 0.0 ? std::sqrt(signal.density[k] / wave.density[k]) : 0.0;
}

void write_psd_file(const std::string& output, const std::string& source, const std::string& command_line,
                    const std::vector<NamedSignal>& signals, const std::vector<PowerSpectrum>& spectra) {
  ResultFile psd(output);
  psd.set_root_attribute("floatdyn_version", version_string);
  psd.set_root_attribute("command_line", command_line);
  psd.set_root_attribute("source", source);
  std::vector<int> ids;
  const int f = psd.declare({"psd/frequency", 1, "Hz", "frequency of each bin"});
  for (const NamedSignal& s : signals)
    ids.push_back(psd.declare({"psd/" + s.name, 1, "(" + s.units + ")^2/Hz",
                               "Welch PSD (Hann, 50 % overlap, " + std::to_string(spectra[0].segments) + " segments)"}));
  psd.start();
  for (size_t k = 0; k < spectra[0].frequency.size(); ++k) {
    psd.append(f, &spectra[0].frequency[k]);
    for (size_t i = 0; i < ids.size(); ++i) psd.append(ids[i], &spectra[i].density[k]);
    psd.end_row();
  }
  psd.finish({}, {});
}

void print_json(const std::vector<NamedSignal>& signals, const std::vector<PowerSpectrum>& spectra, const Band& band) {
  JsonWriter w;
  w.begin_object().key("frequency").array(spectra[0].frequency);
  if (band.given) w.key("band_hz").begin_array().number(band.f1).number(band.f2).end_array();
  for (size_t i = 0; i < signals.size(); ++i) {
    const SpectralSummary m = summarise(spectra[i]);
    w.key(signals[i].name).begin_object().key("density").array(spectra[i].density);
    w.key("m0").number(m.m0).key("peak_period").number(m.peak_period).key("mean_period").number(m.mean_period);
    if (band.given) {
      const SpectralSummary b = summarise(spectra[i], band.f1, band.f2);
      w.key("band").begin_object().key("m0").number(b.m0).key("peak_frequency").number(b.peak_frequency);
      w.key("peak_density").number(b.peak_density);
      w.key("response_per_wave").number(response_per_wave(spectra[i], spectra[0], b.peak_bin)).end_object();
    }
    w.end_object();
  }
  w.end_object();
  std::cout << w.str() << "\n";
}

void print_text(const std::string& file, double from, size_t samples, double segment_seconds,
                const std::vector<NamedSignal>& signals, const std::vector<PowerSpectrum>& spectra, const Band& band) {
  std::ostringstream out;
  out << "spectra of " << file << " from t = " << from << " s (" << samples << " samples, " << spectra[0].segments
      << " Hann segments of " << segment_seconds << " s, 50 % overlap)\n";
  out << "signal              units        std dev   4 sqrt(m0)   Tp [s]   Tm01 [s]\n";
  for (size_t i = 0; i < signals.size(); ++i) {
    const SpectralSummary m = summarise(spectra[i]);
    out << std::left << std::setw(20) << signals[i].name << std::setw(8) << signals[i].units << std::right
        << std::setprecision(4) << std::setw(12) << std::sqrt(m.m0) << std::setw(13) << m.significant << std::fixed
        << std::setprecision(2) << std::setw(9) << m.peak_period << std::setw(11) << m.mean_period << std::defaultfloat
        << "\n";
  }
  if (band.given) {
    out << "in the band " << band.f1 << " to " << band.f2
        << " Hz (|H| = sqrt(S / S_wave) at the band's peak, units per m of wave):\n";
    out << "signal              units        std dev   peak [Hz]   S at peak [units^2/Hz]        |H|\n";
    for (size_t i = 0; i < signals.size(); ++i) {
      const SpectralSummary b = summarise(spectra[i], band.f1, band.f2);
      out << std::left << std::setw(20) << signals[i].name << std::setw(8) << signals[i].units << std::right
          << std::setprecision(4) << std::setw(12) << std::sqrt(b.m0) << std::fixed << std::setprecision(4)
          << std::setw(12) << b.peak_frequency << std::defaultfloat << std::setprecision(4) << std::setw(26)
          << b.peak_density << std::setw(11) << response_per_wave(spectra[i], spectra[0], b.peak_bin) << "\n";
    }
  }
  std::cout << out.str();
}

}  // namespace

int command_spectrum(Arguments& args) {
  const bool from_given = args.has("--from"), segment_given = args.has("--segment");
  const double from_option = from_given ? args.number("--from", "start of the analysed record, s") : 0.0;
  const double segment_option = segment_given ? args.positive("--segment", "Welch segment length, s") : 0.0;
  const Band band = band_option(args);
  const std::string output = args.option("-o", "");
  const bool json = args.flag("--json");
  const std::string file = args.positional("RESULT.h5");
  args.finish();
  if (!output.empty()) check_output_path(output, {file});
  std::vector<double> time;
  try {
    time = read_dataset(file, "time");
  } catch (const std::exception& e) {
    throw InputError(file, "time", std::string("expected a floatdyn result file: ") + e.what());
  }
  if (time.size() < 16) throw InputError(file, "time", "expected at least 16 output rows for a spectrum");
  const double dt = time[1] - time[0];
  const double from = from_given ? from_option : time.front() + 0.1 * (time.back() - time.front());
  const size_t first = static_cast<size_t>(std::lower_bound(time.begin(), time.end(), from - 1e-9 * dt) - time.begin());
  const size_t samples = time.size() - first;
  if (samples < 8) {
    std::ostringstream what;
    what << "expected a start time that leaves at least 8 samples of the record (t = " << time.front() << " to "
         << time.back() << " s), got " << from << " s";
    throw InputError("command line", "--from", what.str());
  }
  const double segment_seconds = segment_given ? segment_option : (time.back() - time[first]) / 8.0;
  if (!(segment_seconds / dt <= static_cast<double>(samples)))
    throw InputError("command line", "--segment", "expected a segment shorter than the record after --from");
  const size_t segment = std::max<size_t>(8, static_cast<size_t>(std::lround(segment_seconds / dt)));
  if (samples < segment)
    throw InputError("command line", "--segment", "expected a segment shorter than the record after --from");
  std::vector<NamedSignal> signals = result_signals(file);
  std::vector<PowerSpectrum> spectra;
  for (NamedSignal& s : signals) {
    s.values.erase(s.values.begin(), s.values.begin() + static_cast<std::ptrdiff_t>(first));
    spectra.push_back(welch_psd(s.values, dt, segment));
  }
  if (band.given && band.f1 > spectra[0].frequency.back())
    throw InputError("command line", "--band", "expected a band below the Nyquist frequency " +
                                                   std::to_string(spectra[0].frequency.back()) + " Hz");
  if (!output.empty()) write_psd_file(output, file, args.command_line(), signals, spectra);
  if (json)
    print_json(signals, spectra, band);
  else
    print_text(file, time[first], samples, static_cast<double>(segment) * dt, signals, spectra, band);
  return exit_ok;
}

}  // namespace floatdyn::cli
