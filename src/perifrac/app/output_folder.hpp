#pragma once
// The output folder of `perifrac run` (docs/output.md): one folder holds one run. A folder
// that holds another run's files is refused unless --overwrite, which removes exactly the
// files perifrac writes there (never anything else) before the new run writes its own, so
// that no old frame, aperture file or summary is left beside the new run's.
#include <string>

namespace perifrac {

// True if `dir` holds another run: its summary.json, or its case.resolved.yaml (a run
// killed before it wrote a summary).
bool holds_a_run(const std::string& dir);

// Throws InputError (exit 2) if `dir` holds a run and `overwrite` is false.
void refuse_other_run(const std::string& dir, bool overwrite);

// Removes what perifrac writes in `dir`: summary.json, case.resolved.yaml, series.csv,
// aperture_*.csv, every STEM.pvd, frames/STEM_NNNNNN.vtu and frames/STEM_fluid_NNNNNN.vtu
// for those stems and `stem` (the new run's), leftover NAME.tmp.PID files of all of these,
// and frames/ itself if that leaves it empty. Returns the number of files removed.
long remove_run_files(const std::string& dir, const std::string& stem);

}  // namespace perifrac
