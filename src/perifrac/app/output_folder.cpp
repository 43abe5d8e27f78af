// The output folder of a run (output_folder.hpp).
#include "perifrac/app/output_folder.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <set>
#include <string_view>
#include <vector>

#include "perifrac/core/error.hpp"

namespace fs = std::filesystem;

namespace perifrac {

namespace {

bool all_digits(std::string_view text) {
  return !text.empty() && std::all_of(text.begin(), text.end(),
                                      [](unsigned char c) { return std::isdigit(c) != 0; });
}

// NAME itself, or NAME.tmp.PID (write_file_atomically's temporary, io/atomic_file.cpp);
// returns NAME, or the whole name if it is no temporary.
std::string_view without_tmp_suffix(std::string_view name) {
  const std::size_t tmp = name.rfind(".tmp.");
  if (tmp != std::string_view::npos && all_digits(name.substr(tmp + 5))) return name.substr(0, tmp);
  return name;
}

bool is_frame_of(std::string_view name, const std::set<std::string>& stems) {
  // STEM_NNNNNN.vtu or STEM_fluid_NNNNNN.vtu (frame_output.cpp): six or more digits; a
  // distributed run's STEM_NNNNNN.pvtu and its pieces STEM_NNNNNN_RANK.vtu.
  if (name.ends_with(".pvtu")) {
    name.remove_suffix(5);
  } else {
    if (!name.ends_with(".vtu")) return false;
    name.remove_suffix(4);
    const std::size_t last = name.rfind('_');
    if (last != std::string_view::npos && last > 0 && all_digits(name.substr(last + 1))) {
      const std::size_t before = name.rfind('_', last - 1);
      // STEM_NNNNNN_RANK: the frame number has six or more digits, the rank fewer
      if (before != std::string_view::npos && last - before - 1 >= 6 && name.size() - last - 1 < 6 &&
          all_digits(name.substr(before + 1, last - before - 1)))
        name = name.substr(0, last);
    }
  }
  const std::size_t underscore = name.rfind('_');
  if (underscore == std::string_view::npos || name.size() - underscore - 1 < 6 ||
      !all_digits(name.substr(underscore + 1)))
    return false;
  std::string_view stem = name.substr(0, underscore);
  if (stems.count(std::string(stem))) return true;
  return stem.ends_with("_fluid") && stems.count(std::string(stem.substr(0, stem.size() - 6)));
}

bool is_run_file(std::string_view name) {
  return name == "summary.json" || name == "case.resolved.yaml" || name == "series.csv" ||
         name == "checkpoint.h5" ||
         name.ends_with(".pvd") || (name.starts_with("aperture_") && name.ends_with(".csv"));
}

}  // namespace

bool holds_a_run(const std::string& dir) {
  std::error_code ec;
  return fs::exists(fs::path(dir) / "summary.json", ec) ||
         fs::exists(fs::path(dir) / "case.resolved.yaml", ec);
}

void refuse_other_run(const std::string& dir, bool overwrite) {
  if (overwrite || !holds_a_run(dir)) return;
  throw InputError(dir, 0, 0, "",
                   "the output folder holds another run (its summary.json or case.resolved.yaml); "
                   "pass --overwrite to replace that run's files, or choose another folder with -o");
}

long remove_run_files(const std::string& dir, const std::string& stem) {
  const fs::path root(dir);
  if (!fs::is_directory(root)) return 0;
  std::set<std::string> stems{stem};
  std::vector<fs::path> doomed;
  for (const auto& entry : fs::directory_iterator(root)) {
    if (!entry.is_regular_file()) continue;
    const std::string name = entry.path().filename().string();
    const std::string_view base = without_tmp_suffix(name);
    if (!is_run_file(base)) continue;
    doomed.push_back(entry.path());
    if (base.ends_with(".pvd") && base == name) stems.insert(std::string(base.substr(0, base.size() - 4)));
  }
  const fs::path frames = root / "frames";
  if (fs::is_directory(frames))
    for (const auto& entry : fs::directory_iterator(frames)) {
      const std::string name = entry.path().filename().string();
      if (entry.is_regular_file() && is_frame_of(without_tmp_suffix(name), stems)) doomed.push_back(entry.path());
    }
  for (const fs::path& path : doomed) fs::remove(path);
  std::error_code ec;
  if (fs::is_directory(frames) && fs::is_empty(frames, ec)) fs::remove(frames, ec);
  return static_cast<long>(doomed.size());
}

}  // namespace perifrac
