// Output writers: atomic file replacement, VTU (base64 payload decoded here
// independently of the writer and compared bit for bit), PVD and CSV series.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "perifrac/io/atomic_file.hpp"
#include "perifrac/model/field_registry.hpp"
#include "perifrac/io/series_writer.hpp"
#include "perifrac/io/vtu_writer.hpp"

namespace fs = std::filesystem;
using namespace perifrac;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> entries(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// Deliberately naive decoder (no shared code with the writer's encoder).
std::vector<unsigned char> base64_decode(const std::string& text) {
  const std::string alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::vector<unsigned char> out;
  std::uint32_t acc = 0;
  int bits = 0;
  for (const char c : text) {
    if (c == '=') break;
    const auto pos = alphabet.find(c);
    if (pos == std::string::npos) continue;  // whitespace
    acc = (acc << 6) | static_cast<std::uint32_t>(pos);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<unsigned char>((acc >> bits) & 0xFFU));
    }
  }
  return out;
}

struct DecodedArray {
  std::string type;
  int components = 0;
  std::vector<unsigned char> bytes;  // payload after the UInt64 header
};

// Text of attribute `attr` in the tag that starts at `tag_pos`.
std::string attribute(const std::string& xml, std::size_t tag_pos, const std::string& attr) {
  const auto tag_end = xml.find('>', tag_pos);
  const auto key = xml.find(" " + attr + "=\"", tag_pos);
  if (key == std::string::npos || key > tag_end) return {};
  const auto begin = key + attr.size() + 3;
  return xml.substr(begin, xml.find('"', begin) - begin);
}

// Finds <DataArray ... Name="name" ...> and decodes its base64 body, checking
// that the UInt64 header matches the payload length. (Plain string search, not
// std::regex: GCC 12's <regex> trips -Wmaybe-uninitialized at some -O levels.)
DecodedArray decode_array(const std::string& xml, const std::string& name) {
  DecodedArray a;
  const auto named = xml.find("Name=\"" + name + "\"");
  if (named == std::string::npos) {
    ADD_FAILURE() << "no DataArray named " << name;
    return a;
  }
  const auto tag = xml.rfind("<DataArray ", named);
  EXPECT_EQ(attribute(xml, tag, "format"), "binary") << name;
  a.type = attribute(xml, tag, "type");
  a.components = std::stoi(attribute(xml, tag, "NumberOfComponents"));
  const auto body = xml.find('>', tag) + 1;
  const auto raw = base64_decode(xml.substr(body, xml.find("</DataArray>", body) - body));
  EXPECT_GE(raw.size(), 8U);
  if (raw.size() < 8) return a;
  std::uint64_t header = 0;
  std::memcpy(&header, raw.data(), 8);
  a.bytes.assign(raw.begin() + 8, raw.end());
  EXPECT_EQ(header, a.bytes.size()) << name;
  return a;
}

template <class T>
std::vector<T> as(const DecodedArray& a) {
  std::vector<T> v(a.bytes.size() / sizeof(T));
  EXPECT_EQ(v.size() * sizeof(T), a.bytes.size());
  if (!v.empty()) std::memcpy(v.data(), a.bytes.data(), v.size() * sizeof(T));
  return v;
}

class OutputWriters : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("perifrac_out_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(dir_, ignored);
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

// Values chosen to catch any text round trip: non-terminating binary
// fractions, signed zero, a subnormal and the extremes.
const std::vector<double> kTricky = {0.1,
                                     -0.0,
                                     1.0 / 3.0,
                                     std::numeric_limits<double>::denorm_min(),
                                     std::numeric_limits<double>::max(),
                                     -1e-300,
                                     6.02214076e23,
                                     2.0 / 3.0,
                                     -7.25};

}  // namespace

TEST_F(OutputWriters, AtomicWriteReplacesContentAndLeavesNoTemp) {
  const auto p = path("a.txt");
  write_file_atomically(p, "first version, longer than the second");
  EXPECT_EQ(slurp(p), "first version, longer than the second");
  write_file_atomically(p, "second");
  EXPECT_EQ(slurp(p), "second");
  write_file_atomically(p, "");
  EXPECT_EQ(slurp(p), "");
  EXPECT_EQ(entries(dir_), std::vector<std::string>{"a.txt"});
}

TEST_F(OutputWriters, AtomicWriteIntoMissingDirectoryThrowsWithPath) {
  const auto p = path("missing/sub/a.txt");
  try {
    write_file_atomically(p, "x");
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << e.what();
  }
  EXPECT_TRUE(entries(dir_).empty());
}

TEST_F(OutputWriters, AtomicWriteOverDirectoryFailsAndCleansUp) {
  // The rename step fails (target is a non-empty directory): the temp must go.
  fs::create_directories(dir_ / "target" / "child");
  EXPECT_THROW(write_file_atomically(path("target"), "x"), std::runtime_error);
  EXPECT_EQ(entries(dir_), std::vector<std::string>{"target"});
}

TEST_F(OutputWriters, VtuHeaderCountsAndFieldNames) {
  const long n = 5;
  std::vector<double> xyz(3 * n, 0.5);
  FieldRegistry reg;
  reg.add({"displacement", 3, [](long, double* o) { o[0] = o[1] = o[2] = 0; }});
  reg.add({"damage", 1, [](long i, double* o) { *o = 0.1 * static_cast<double>(i); }});
  reg.add({"material", 1, [](long, double* o) { *o = 2; }, true});
  write_vtu(path("f.vtu"), n, xyz, reg);

  const auto xml = slurp(path("f.vtu"));
  EXPECT_NE(xml.find(R"(<VTKFile type="UnstructuredGrid" version="1.0" byte_order="LittleEndian" )"
                     R"(header_type="UInt64">)"),
            std::string::npos);
  EXPECT_NE(xml.find(R"(NumberOfPoints="5" NumberOfCells="5")"), std::string::npos);
  EXPECT_EQ(decode_array(xml, "displacement").components, 3);
  EXPECT_EQ(decode_array(xml, "displacement").type, "Float64");
  EXPECT_EQ(decode_array(xml, "damage").components, 1);
  EXPECT_EQ(decode_array(xml, "material").type, "Int32");
  EXPECT_EQ(entries(dir_), std::vector<std::string>{"f.vtu"});
}

TEST_F(OutputWriters, VtuPayloadDecodesToExactValues) {
  const long n = static_cast<long>(kTricky.size());
  std::vector<double> xyz;
  for (long i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    xyz.insert(xyz.end(), {kTricky[k], -kTricky[k], static_cast<double>(i)});
  }
  FieldRegistry reg;
  reg.add({"velocity", 3, [&](long i, double* o) {
             const auto k = static_cast<std::size_t>(i);
             o[0] = kTricky[k] * 3.0;
             o[1] = kTricky[(k + 1) % kTricky.size()];
             o[2] = std::numeric_limits<double>::quiet_NaN();  // kept bit for bit too
           }});
  reg.add({"body", 1, [](long i, double* o) { *o = static_cast<double>(i % 3 - 1); }, true});
  write_vtu(path("exact.vtu"), n, xyz, reg);
  const auto xml = slurp(path("exact.vtu"));

  const auto pts = as<double>(decode_array(xml, "Points"));
  ASSERT_EQ(pts.size(), xyz.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    EXPECT_EQ(std::bit_cast<std::uint64_t>(pts[i]), std::bit_cast<std::uint64_t>(xyz[i])) << i;
  }
  const auto vel = as<double>(decode_array(xml, "velocity"));
  ASSERT_EQ(vel.size(), 3 * kTricky.size());
  for (std::size_t k = 0; k < kTricky.size(); ++k) {
    EXPECT_EQ(std::bit_cast<std::uint64_t>(vel[3 * k]), std::bit_cast<std::uint64_t>(kTricky[k] * 3.0));
    EXPECT_EQ(std::bit_cast<std::uint64_t>(vel[3 * k + 1]),
              std::bit_cast<std::uint64_t>(kTricky[(k + 1) % kTricky.size()]));
    EXPECT_TRUE(std::isnan(vel[3 * k + 2]));
  }
  const auto body = as<std::int32_t>(decode_array(xml, "body"));
  ASSERT_EQ(body.size(), kTricky.size());
  for (std::size_t i = 0; i < body.size(); ++i) EXPECT_EQ(body[i], static_cast<int>(i % 3) - 1);

  const auto conn = as<std::int64_t>(decode_array(xml, "connectivity"));
  const auto offs = as<std::int64_t>(decode_array(xml, "offsets"));
  const auto types = as<std::uint8_t>(decode_array(xml, "types"));
  ASSERT_EQ(conn.size(), kTricky.size());
  ASSERT_EQ(offs.size(), kTricky.size());
  ASSERT_EQ(types.size(), kTricky.size());
  for (std::size_t i = 0; i < conn.size(); ++i) {
    EXPECT_EQ(conn[i], static_cast<std::int64_t>(i));
    EXPECT_EQ(offs[i], static_cast<std::int64_t>(i + 1));
    EXPECT_EQ(types[i], 1);
  }
}

TEST_F(OutputWriters, VtuBase64LengthsCoverEveryPadding) {
  // Payload sizes 8 + {0,1,2} mod 3 exercise all three base64 tails.
  for (long n = 0; n < 4; ++n) {
    FieldRegistry reg;
    reg.add({"material", 1, [](long i, double* o) { *o = static_cast<double>(i + 7); }, true});
    const std::vector<double> xyz(static_cast<std::size_t>(3 * n), 1.25);
    write_vtu(path("p.vtu"), n, xyz, reg);
    const auto xml = slurp(path("p.vtu"));
    const auto mat = as<std::int32_t>(decode_array(xml, "material"));
    ASSERT_EQ(mat.size(), static_cast<std::size_t>(n));
    for (std::size_t i = 0; i < mat.size(); ++i) EXPECT_EQ(mat[i], static_cast<int>(i) + 7);
    EXPECT_EQ(as<std::uint8_t>(decode_array(xml, "types")).size(), static_cast<std::size_t>(n));
  }
}

TEST_F(OutputWriters, VtuWithZeroPointsIsValid) {
  FieldRegistry reg;
  reg.add({"damage", 1, [](long, double* o) { *o = 0; }});
  write_vtu(path("empty.vtu"), 0, {}, reg);
  const auto xml = slurp(path("empty.vtu"));
  EXPECT_NE(xml.find(R"(NumberOfPoints="0" NumberOfCells="0")"), std::string::npos);
  EXPECT_TRUE(decode_array(xml, "damage").bytes.empty());
  EXPECT_TRUE(decode_array(xml, "Points").bytes.empty());
  EXPECT_NE(xml.find("</VTKFile>"), std::string::npos);
}

TEST_F(OutputWriters, VtuRejectsBadArguments) {
  FieldRegistry reg;
  EXPECT_THROW(write_vtu(path("bad.vtu"), 2, std::vector<double>(5), reg), std::invalid_argument);
  reg.add({"nogetter", 1, {}});
  EXPECT_THROW(write_vtu(path("bad.vtu"), 0, {}, reg), std::invalid_argument);
  FieldRegistry ints;
  ints.add({"material", 1, [](long, double* o) { *o = 1e12; }, true});
  EXPECT_THROW(write_vtu(path("bad.vtu"), 1, std::vector<double>(3), ints), std::runtime_error);
  EXPECT_TRUE(entries(dir_).empty());
}

TEST_F(OutputWriters, PvdListsFramesWithExactTimes) {
  PvdSeries pvd(path("case.pvd"));
  const std::vector<double> times = {0.0, 1e-8, 0.1 + 0.2, 2.5e-3};
  for (std::size_t k = 0; k < times.size(); ++k) {
    pvd.add(times[k], "frames/case_" + std::to_string(k) + ".vtu");
  }
  const auto xml = slurp(path("case.pvd"));
  EXPECT_NE(xml.find(R"(<VTKFile type="Collection")"), std::string::npos);
  std::size_t k = 0;
  for (auto pos = xml.find("<DataSet "); pos != std::string::npos;
       pos = xml.find("<DataSet ", pos + 1), ++k) {
    ASSERT_LT(k, times.size());
    const auto t = attribute(xml, pos, "timestep");
    EXPECT_EQ(std::strtod(t.c_str(), nullptr), times[k]) << t;
    EXPECT_EQ(attribute(xml, pos, "file"), "frames/case_" + std::to_string(k) + ".vtu");
  }
  EXPECT_EQ(k, times.size());
  EXPECT_EQ(entries(dir_), std::vector<std::string>{"case.pvd"});
}

TEST_F(OutputWriters, SeriesCsvHasHeaderRowsAndExactValues) {
  SeriesWriter s(path("series.csv"), {"step", "time", "energy"});
  EXPECT_EQ(s.columns().size(), 3U);
  s.flush();
  EXPECT_EQ(slurp(path("series.csv")), "step,time,energy\n");
  s.add_row({0, 0.0, 0.1});
  s.add_row({10, 1e-8, 1.0 / 3.0});
  s.flush();
  EXPECT_EQ(s.rows(), 2U);

  std::istringstream in(slurp(path("series.csv")));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "step,time,energy");
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::istringstream cells(line);
    std::string cell;
    while (std::getline(cells, cell, ',')) row.push_back(std::strtod(cell.c_str(), nullptr));
    rows.push_back(row);
  }
  ASSERT_EQ(rows.size(), 2U);
  EXPECT_EQ(rows[0], (std::vector<double>{0, 0.0, 0.1}));
  EXPECT_EQ(rows[1], (std::vector<double>{10, 1e-8, 1.0 / 3.0}));
  EXPECT_EQ(entries(dir_), std::vector<std::string>{"series.csv"});
}

TEST_F(OutputWriters, SeriesRejectsWrongRowSize) {
  SeriesWriter s(path("series.csv"), {"a", "b"});
  EXPECT_THROW(s.add_row({1.0}), std::invalid_argument);
  EXPECT_THROW(s.add_row({1.0, 2.0, 3.0}), std::invalid_argument);
  EXPECT_EQ(s.rows(), 0U);
  EXPECT_THROW(SeriesWriter(path("none.csv"), {}), std::invalid_argument);
}

TEST_F(OutputWriters, SeriesQuotesAwkwardColumnNames) {
  SeriesWriter s(path("q.csv"), {"t", "tip,x", "say \"hi\""});
  s.add_row({1, 2, 3});
  s.flush();
  EXPECT_EQ(slurp(path("q.csv")), "t,\"tip,x\",\"say \"\"hi\"\"\"\n1,2,3\n");
}
