// The HDF5 result file: exact round trips of records with real solver content, atomic
// replacement, and clear refusals of files that are not complete thom files.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "io/h5_digest.hpp"
#include "io/h5_handle.hpp"
#include "io/h5_table.hpp"
#include "io/result_file.hpp"
#include "io/sha256.hpp"
#include "io/stored_config.hpp"
#include "record_compare.hpp"
#include "sample_run.hpp"

namespace fs = std::filesystem;
using namespace thom;

namespace {

std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_bytes(const fs::path& p, const std::string& bytes) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << bytes;
}

// Entries of `dir` other than `keep`.
std::vector<std::string> strays(const fs::path& dir, const std::vector<std::string>& keep) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (std::find(keep.begin(), keep.end(), name) == keep.end()) out.push_back(name);
  }
  return out;
}

class ResultFile : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("thom_io_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  // read_run_file must refuse `file` with one line that names it, leaving it untouched.
  void expect_refused(const std::string& file, const std::string& why) {
    const std::string before = read_bytes(file);
    try {
      read_run_file(file);
      ADD_FAILURE() << "read_run_file accepted " << file;
    } catch (const FileError& e) {
      const std::string msg = e.what();
      EXPECT_EQ(msg.rfind(file + ": ", 0), 0u) << msg;
      EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
      EXPECT_NE(msg.find(why), std::string::npos) << msg;
    }
    EXPECT_EQ(read_bytes(file), before) << "the refused file was modified";
  }

  fs::path dir_;
};

TEST_F(ResultFile, InterruptedSweepRoundTripsExactly) {
  const RunRecord run = samples::interrupted_sweep_record();
  // The sample must exercise every kind of content, or the round trip proves little.
  ASSERT_EQ(run.cells.size(), 4u);
  ASSERT_FALSE(run.cells[0].report.nodes.empty());
  ASSERT_FALSE(run.cells[0].internal_motion.lines.empty());
  ASSERT_FALSE(run.cells[0].singular_set.empty());
  ASSERT_FALSE(run.cells[1].complete);
  ASSERT_FALSE(run.cells[1].collected.cusps.empty());
  ASSERT_FALSE(run.cells[1].collected.cusp_undecided.empty());
  ASSERT_FALSE(run.cells[1].collected.ball_roots.empty());
  ASSERT_FALSE(run.cells[1].collected.node_undecided.empty());
  ASSERT_FALSE(run.cells[2].report.cusps.empty());
  ASSERT_FALSE(run.cells[2].report.cusp_undecided.empty());
  ASSERT_FALSE(run.outstanding.empty());
  ASSERT_EQ(run.cells[3].role, CellRole::Verification);  // an open verification design
  ASSERT_GT(run.cells[3].collected.cusp_stats.boxes, 0u);
  ASSERT_EQ(run.verified.size(), 2u);                      // and two finished ones
  ASSERT_NE(run.verified[0].verdict, run.verified[1].verdict);

  const std::string file = path("sweep.h5");
  write_run_file(file, run);
  samples::expect_same_record(run, read_run_file(file));
}

TEST_F(ResultFile, SingleCaseRoundTripsExactly) {
  const RunRecord run = samples::case_e_record(false);
  ASSERT_EQ(run.cells.size(), 1u);
  ASSERT_EQ(run.cells[0].report.cusps.size(), 4u);  // paper, Table 1, case e
  const std::string file = path("e.h5");
  write_run_file(file, run);
  const RunRecord back = read_run_file(file);
  EXPECT_FALSE(back.is_sweep);
  samples::expect_same_record(run, back);
}

TEST_F(ResultFile, OpensWithH5dump) {
  if (std::system("command -v h5dump > /dev/null 2>&1") != 0) GTEST_SKIP() << "no h5dump";
  const std::string file = path("e.h5");
  write_run_file(file, samples::case_e_record(false));
  EXPECT_EQ(std::system(("h5dump " + file + " > /dev/null 2>&1").c_str()), 0);
  // h5dump itself fails on a foreign file, so the check above can fail.
  write_bytes(path("junk.h5"), "not HDF5 at all");
  EXPECT_NE(std::system(("h5dump " + path("junk.h5") + " > /dev/null 2>&1").c_str()), 0);
}

TEST_F(ResultFile, ReplacesAnExistingFileAtomically) {
  const std::string file = path("run.h5");
  RunRecord first = samples::case_e_record(false);
  first.status = "running";
  write_run_file(file, first);
  const std::string old_bytes = read_bytes(file);
  struct stat before {};
  ASSERT_EQ(::stat(file.c_str(), &before), 0);
  // A reader holding the old file open keeps seeing the complete old file: the new one
  // is a different file renamed over the name, never the old one rewritten in place.
  std::ifstream reader(file, std::ios::binary);

  RunRecord second = first;
  second.status = "complete";
  second.wall_seconds = 99.0;
  write_run_file(file, second);

  struct stat after {};
  ASSERT_EQ(::stat(file.c_str(), &after), 0);
  EXPECT_NE(before.st_ino, after.st_ino);
  std::ostringstream seen;
  seen << reader.rdbuf();
  EXPECT_EQ(seen.str(), old_bytes);
  EXPECT_EQ(read_run_file(file).status, "complete");
  EXPECT_EQ(read_run_file(file).wall_seconds, 99.0);
  EXPECT_EQ(strays(dir_, {"run.h5"}), std::vector<std::string>{});
}

TEST_F(ResultFile, FailedWriteLeavesTargetAndNoTemporary) {
  const std::string file = path("run.h5");
  RunRecord run = samples::case_e_record(false);
  write_run_file(file, run);
  const std::string bytes = read_bytes(file);
  run.is_sweep = true;
  run.sweep_parameters = {"d5"};  // no such parameter: the writer gives up midway
  try {
    write_run_file(file, run);
    ADD_FAILURE() << "wrote a sweep over an unknown parameter";
  } catch (const FileError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(file + ": ", 0), 0u) << e.what();
  }
  EXPECT_EQ(read_bytes(file), bytes);
  EXPECT_EQ(strays(dir_, {"run.h5"}), std::vector<std::string>{});
}

TEST_F(ResultFile, WriteIntoMissingDirectoryFails) {
  const std::string file = path("no/such/dir/run.h5");
  EXPECT_THROW(write_run_file(file, samples::case_e_record(false)), FileError);
  EXPECT_EQ(strays(dir_, {}), std::vector<std::string>{});
}

TEST_F(ResultFile, RefusesTruncatedFiles) {
  const std::string good = path("good.h5");
  write_run_file(good, samples::interrupted_sweep_record());
  const std::string bytes = read_bytes(good);
  ASSERT_GT(bytes.size(), 4096u);
  for (const double fraction : {0.9, 0.5, 0.1}) {
    const std::string cut = path("cut.h5");
    write_bytes(cut, bytes.substr(0, static_cast<std::size_t>(fraction * bytes.size())));
    expect_refused(cut, "damaged");
  }
}

TEST_F(ResultFile, RefusesRandomBytes) {
  std::mt19937 gen(7);
  std::string junk(10000, '\0');
  for (char& c : junk) c = static_cast<char>(gen());
  write_bytes(path("random.h5"), junk);
  expect_refused(path("random.h5"), "not an HDF5 file");
}

TEST_F(ResultFile, RefusesForeignHdf5Files) {
  // A valid HDF5 file with a dataset, written by "someone else": no format attribute.
  const std::string file = path("foreign.h5");
  {
    const hid_t f = H5Fcreate(file.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    const hsize_t dims[1] = {3};
    const hid_t space = H5Screate_simple(1, dims, nullptr);
    const hid_t d = H5Dcreate2(f, "cusps", H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    const double v[3] = {1, 2, 3};
    H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v);
    H5Dclose(d);
    H5Sclose(space);
    ASSERT_GE(H5Fclose(f), 0);
  }
  expect_refused(file, "not a thom result file");
}

TEST_F(ResultFile, RefusesOtherFormatNames) {
  const std::string file = path("other.h5");
  {
    const hid_t f = H5Fcreate(file.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    const hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, 6);
    const hid_t space = H5Screate(H5S_SCALAR);
    const hid_t a = H5Acreate2(f, "format", type, space, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(a, type, "thom-9");
    H5Aclose(a);
    H5Sclose(space);
    H5Tclose(type);
    ASSERT_GE(H5Fclose(f), 0);
  }
  expect_refused(file, "format 'thom-9'");
}

// A thom file with one dataset unlinked: named in the refusal.
TEST_F(ResultFile, RefusesFilesWithMissingDatasets) {
  const std::string file = path("holed.h5");
  write_run_file(file, samples::case_e_record(false));
  {
    const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    ASSERT_GE(H5Ldelete(f, "/nodes/ball", H5P_DEFAULT), 0);
    ASSERT_GE(H5Fclose(f), 0);
  }
  expect_refused(file, "'/nodes/ball' is missing");
}

// A thom file whose cusp rows point at a cell that does not exist.
TEST_F(ResultFile, RefusesFilesWithDanglingCells) {
  const std::string file = path("dangling.h5");
  write_run_file(file, samples::case_e_record(false));
  {
    const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    const hid_t d = H5Dopen2(f, "/cusps/cell", H5P_DEFAULT);
    const std::int32_t cells[4] = {0, 0, 5, 0};
    ASSERT_GE(H5Dwrite(d, H5T_NATIVE_INT32, H5S_ALL, H5S_ALL, H5P_DEFAULT, cells), 0);
    H5Dclose(d);
    ASSERT_GE(H5Fclose(f), 0);
  }
  expect_refused(file, "cell 5");
}

// /verify rows and verification cells that do not fit the cells: named in the refusal.
TEST_F(ResultFile, RefusesInconsistentVerification) {
  const auto poke = [&](const std::string& name, const char* dataset, auto value, hid_t type) {
    const std::string file = path(name);
    write_run_file(file, samples::interrupted_sweep_record());
    const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    EXPECT_GE(f, 0);
    const hid_t d = H5Dopen2(f, dataset, H5P_DEFAULT);
    const hid_t space = H5Dget_space(d);
    hsize_t n = 0;
    H5Sget_simple_extent_dims(space, &n, nullptr);
    std::vector<decltype(value)> v(n, value);
    EXPECT_GE(H5Dwrite(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), 0);
    H5Sclose(space);
    H5Dclose(d);
    EXPECT_GE(H5Fclose(f), 0);
    return file;
  };
  expect_refused(poke("verdict.h5", "/verify/verdict", std::int8_t{7}, H5T_NATIVE_INT8), "unknown verdict 7");
  expect_refused(poke("cell.h5", "/verify/cell", std::int32_t{3}, H5T_NATIVE_INT32), "sweep cell 3");
  // Every cell a verification design: sweep cells must come first.
  expect_refused(poke("role.h5", "/cells/role", std::int8_t{1}, H5T_NATIVE_INT8), "/cells");
  // The open design said to verify cell 2, which is not proved.
  expect_refused(poke("verifies.h5", "/cells/verifies", std::int32_t{2}, H5T_NATIVE_INT32), "is not proved");
}

TEST_F(ResultFile, RefusesMissingFilesAndDirectories) {
  for (const std::string& p : {path("absent.h5"), dir_.string()}) {
    try {
      read_run_file(p);
      ADD_FAILURE() << p;
    } catch (const FileError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(p + ": ", 0), 0u) << e.what();
    }
  }
}

TEST_F(ResultFile, CheckWritableTouchesNothing) {
  EXPECT_NO_THROW(check_writable(path("new.h5")));
  EXPECT_EQ(strays(dir_, {}), std::vector<std::string>{});  // nothing created

  const std::string existing = path("old.h5");
  write_bytes(existing, "previous content");
  struct stat before {};
  ASSERT_EQ(::stat(existing.c_str(), &before), 0);
  EXPECT_NO_THROW(check_writable(existing));
  struct stat after {};
  ASSERT_EQ(::stat(existing.c_str(), &after), 0);
  EXPECT_EQ(read_bytes(existing), "previous content");
  EXPECT_EQ(before.st_mtim.tv_nsec, after.st_mtim.tv_nsec);
  EXPECT_EQ(before.st_mtim.tv_sec, after.st_mtim.tv_sec);

  EXPECT_THROW(check_writable(path("missing/new.h5")), FileError);
  EXPECT_THROW(check_writable(dir_.string()), FileError);  // a directory is not a file
  EXPECT_THROW(check_writable(existing + "/x.h5"), FileError);  // parent is a file
  EXPECT_THROW(check_writable(""), FileError);
}

TEST_F(ResultFile, CheckWritableRefusesReadOnlyPlaces) {
  if (::geteuid() == 0) GTEST_SKIP() << "root may write anywhere";
  const fs::path locked = dir_ / "locked";
  fs::create_directories(locked);
  const std::string ro = path("ro.h5");
  write_bytes(ro, "x");
  fs::permissions(locked, fs::perms::owner_read | fs::perms::owner_exec);
  fs::permissions(ro, fs::perms::owner_read);
  EXPECT_THROW(check_writable((locked / "new.h5").string()), FileError);
  EXPECT_THROW(check_writable(ro), FileError);
  fs::permissions(locked, fs::perms::owner_all);
}


// ---- issue 13: content digest, outputs that are inputs, non-regular files

TEST(Sha256, KnownVectors) {
  auto hex = [](const std::string& s) {
    Sha256 h;
    h.update(s);
    return Sha256::hex(h.finish());
  };
  EXPECT_EQ(hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  Sha256 million;
  const std::string a(1000, 'a');
  for (int i = 0; i < 1000; ++i) million.update(a);
  EXPECT_EQ(Sha256::hex(million.finish()), "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

namespace {

// Opens `file` read-write, applies `edit`, and (with `reseal`) writes its digest again.
template <class F>
void edit_file(const std::string& file, F&& edit, bool reseal = false) {
  h5::silence_errors();
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  edit(f);
  if (reseal) {
    H5Adelete(f, h5::kDigestAttribute);
    h5::write_attribute(f, "/", h5::kDigestAttribute, h5::content_digest(f));
  }
  ASSERT_GE(H5Fclose(f), 0);
}

void set_string_attribute(hid_t f, const char* name, const std::string& value) {
  H5Adelete(f, name);
  h5::write_attribute(f, "/", name, value);
}

// A string as other writers store it (h5py's default): variable-length, in the global heap.
void set_variable_string_attribute(hid_t f, const char* name, const std::string& value) {
  H5Adelete(f, name);
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, H5T_VARIABLE);
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t a = H5Acreate2(f, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
  const char* p = value.c_str();
  H5Awrite(a, type, &p);
  H5Aclose(a), H5Sclose(space), H5Tclose(type);
}

}  // namespace

TEST_F(ResultFile, EveryFileCarriesTheDigestOfItsContent) {
  const std::string file = path("d.h5");
  write_run_file(file, samples::interrupted_sweep_record());
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  const std::string stored = h5::read_string_attribute(f, "/", h5::kDigestAttribute);
  EXPECT_EQ(stored.rfind("sha256:", 0), 0u);
  EXPECT_EQ(stored.size(), 7u + 64u);
  EXPECT_EQ(h5::content_digest(f), stored);
  H5Fclose(f);
  EXPECT_NO_THROW(read_run_file(file));
}

// Before: an edited config (r2 = 0.5 -> 0.9) or status (interrupted -> complete) was
// resumed from, silently.
TEST_F(ResultFile, RefusesEditedFiles) {
  const RunRecord run = samples::interrupted_sweep_record();
  const std::string config = path("config.h5"), status = path("status.h5"), numbers = path("numbers.h5");
  for (const std::string& f : {config, status, numbers}) write_run_file(f, run);
  std::string text = run.config_text;
  ASSERT_NE(text.find("r2 = 0.2"), std::string::npos);
  text.replace(text.find("r2 = 0.2"), 8, "r2 = 0.9");
  edit_file(config, [&](hid_t f) { set_string_attribute(f, "config", text); });
  expect_refused(config, "modified after thom wrote it");
  edit_file(status, [&](hid_t f) { set_string_attribute(f, "status", "complete"); });
  expect_refused(status, "modified after thom wrote it");
  edit_file(numbers, [&](hid_t f) {
    const hid_t d = H5Dopen2(f, "/checkpoint/boxes", H5P_DEFAULT);
    std::vector<double> v;
    const hid_t space = H5Dget_space(d);
    hsize_t dims[3] = {};
    H5Sget_simple_extent_dims(space, dims, nullptr);
    v.resize(dims[0] * dims[1] * dims[2]);  // [B, kFlatDims, 2]
    H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
    v[0] += 0.125;
    H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
    H5Sclose(space), H5Dclose(d);
  });
  expect_refused(numbers, "modified after thom wrote it");
}

TEST_F(ResultFile, RefusesFilesWithoutADigestAndCompleteFilesWithWorkLeft) {
  const std::string old = path("old.h5"), done = path("done.h5");
  write_run_file(old, samples::interrupted_sweep_record());
  edit_file(old, [](hid_t f) { H5Adelete(f, h5::kDigestAttribute); });
  expect_refused(old, "no content digest");
  // Sealed again (the digest matches), but complete with work left: still refused.
  write_run_file(done, samples::interrupted_sweep_record());
  edit_file(done, [](hid_t f) { set_string_attribute(f, "status", "complete"); }, true);
  expect_refused(done, "status is 'complete' but");
}

// Before: strings were variable-length, kept in HDF5's global heap, which has no checksum;
// one flipped bit there crashed --resume and thom_report (a CI run met it). Now every byte
// of metadata is checksummed: no global heap, no version-1 B-tree (unchecksummed chunk index).
TEST_F(ResultFile, EveryByteOfMetadataIsChecksummed) {
  const std::string file = path("m.h5");
  write_run_file(file, samples::interrupted_sweep_record());
  const std::string bytes = read_bytes(file);
  EXPECT_EQ(bytes.find("GCOL"), std::string::npos) << "a global heap collection";
  EXPECT_EQ(bytes.find("TREE"), std::string::npos) << "a version-1 B-tree";
  EXPECT_NE(bytes.find("OHDR"), std::string::npos) << "no version-2 object header: not the format expected";
}

// A variable-length string is refused unread, the 'format' of a thom-1 file by name.
TEST_F(ResultFile, RefusesVariableLengthStringsUnread) {
  const std::string status = path("status.h5"), format = path("format.h5");
  for (const std::string& f : {status, format}) write_run_file(f, samples::interrupted_sweep_record());
  edit_file(status, [](hid_t f) { set_variable_string_attribute(f, "status", "interrupted"); });
  expect_refused(status, "attribute 'status' of '/' is a variable-length string");
  edit_file(format, [](hid_t f) { set_variable_string_attribute(f, "format", "thom-1"); });
  expect_refused(format, "its 'format' is a variable-length string");
}

// One bit flipped at seeded places all over a file: refused or read, never a crash or a hang.
TEST_F(ResultFile, SurvivesFlippedBitsAnywhere) {
  const std::string good = path("good.h5"), bad = path("bad.h5");
  write_run_file(good, samples::interrupted_sweep_record());
  const std::string bytes = read_bytes(good);
  std::mt19937 rng(17);
  int refused = 0;
  const int flips = 400;
  for (int i = 0; i < flips; ++i) {
    std::string b = bytes;
    const std::size_t at = std::uniform_int_distribution<std::size_t>(0, b.size() - 1)(rng);
    b[at] = static_cast<char>(b[at] ^ (1 << std::uniform_int_distribution<int>(0, 7)(rng)));
    write_bytes(bad, b);
    try {
      read_run_file(bad);
    } catch (const FileError&) {
      ++refused;
    }
  }
  // Many bytes of an HDF5 file are unused space; a flip there changes nothing.
  EXPECT_GE(refused, flips / 4);
}

TEST_F(ResultFile, StoredConfigIsNamedByTheResultFileAndMustMatchItsCells) {
  RunRecord run = samples::case_e_record(false);
  EXPECT_NO_THROW(stored_config(run, "e.h5"));
  RunRecord edited = run;
  edited.config_text.replace(edited.config_text.find("r2 = 0.5"), 8, "r2 = 0.9");
  try {
    stored_config(edited, "e.h5");
    ADD_FAILURE();
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("e.h5: does not match its own config: cell 0 has r2"), std::string::npos)
        << e.what();
  }
  edited.config_text.replace(edited.config_text.find("r2 = 0.9"), 8, "r2 = zz.");
  try {
    stored_config(edited, "e.h5");
    ADD_FAILURE();
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("e.h5[config]:", 0), 0u) << e.what();  // not the .cfg's name
  }
  EXPECT_EQ(stored_config(run, "e.h5").path, run.config_path);
}

TEST_F(ResultFile, AnOutputIsNeverAnInput) {
  const std::string cfg = path("X.cfg");
  write_bytes(cfg, "[manipulator]\nd2 = 1\n");
  fs::create_hard_link(cfg, path("hard.cfg"));
  fs::create_symlink(cfg, path("soft.h5"));
  for (const std::string& out : {cfg, path("hard.cfg"), path("soft.h5"), (dir_ / "." / "X.cfg").string()})
    EXPECT_THROW(check_output(out, {cfg}), FileError) << out;
  EXPECT_NO_THROW(check_output(path("new.h5"), {cfg}));
  EXPECT_EQ(read_bytes(cfg), "[manipulator]\nd2 = 1\n");
}

TEST_F(ResultFile, OutputsWhoseTemporaryCannotBeCreatedAreRefused) {
  // Before: accepted, then an uncaught FileError at the first write (exit 134).
  const std::string long_name = path(std::string(250, 'x') + ".h5");
  EXPECT_THROW(check_writable(long_name), FileError);
  EXPECT_THROW(check_writable("/proc/thom_result.h5"), FileError);
  const std::string fifo = path("fifo.h5");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_THROW(check_writable(fifo), FileError);  // renaming over it would replace it
  EXPECT_EQ(strays(dir_, {"fifo.h5"}), std::vector<std::string>{});
}

TEST_F(ResultFile, RefusesNonRegularFiles) {
  const std::string fifo = path("fifo.h5");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  try {
    read_run_file(fifo);  // before: blocked in HDF5
    ADD_FAILURE();
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("not a regular file"), std::string::npos) << e.what();
  }
}

TEST(FileErrorText, IsOnePrintableLine) {
  const FileError e(std::string("a\nb\x1b[2J\0c", 9));
  EXPECT_EQ(std::string(e.what()), "a\\x0ab\\x1b[2J\\x00c");
}

}  // namespace
