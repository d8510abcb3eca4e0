// No false success: a result that did not reach its reader (stdout on a full disk, an output file
// too large, a directory that cannot be written) or that holds a NaN or an infinity ends the run
// with an error naming what and why, never with exit code 0.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "cli_support.hpp"

namespace {

namespace fs = std::filesystem;
using namespace rota::test;

const std::string kCus15 = std::string(ROTA_EXAMPLES) + "/chandra_cus15.yaml";

class OutputFailures : public CliTest {
 protected:
  OutputFailures() : CliTest("output_failures") {}
  Output shell(const std::string& script) const { return run_shell(script, dir_); }
  // Leaves dir_ removable whatever a test changed.
  void TearDown() override {
    std::error_code ec;
    for (const auto& e : fs::recursive_directory_iterator(dir_, ec))
      if (e.is_directory()) fs::permissions(e.path(), fs::perms::owner_all, fs::perm_options::add, ec);
    CliTest::TearDown();
  }
};

constexpr const char* kStdoutFull = "error: writing the standard output: No space left on device\n";

TEST_F(OutputFailures, AFullStandardOutputIsAnError) {
  const std::string rota = rota_command() + " ";
  for (const std::string& args : {"section '" + kCus15 + "' --json", "section '" + kCus15 + "'", std::string("schema"),
                                 "check '" + kCus15 + "'", std::string("--help")}) {
    const Output o = shell(rota + args + " >/dev/full");
    EXPECT_EQ(o.code, 1) << args << "\n" << o.err;
    EXPECT_NE(o.err.find(kStdoutFull), std::string::npos) << args << "\n" << o.err;
  }
  // the same runs into a file succeed
  EXPECT_EQ(shell(rota + "section '" + kCus15 + "' --json").code, 0);
}

// A run whose printed results are lost does not replace its output directory either.
TEST_F(OutputFailures, AFullStandardOutputWritesNoOutputDirectory) {
  const fs::path out = dir_ / "out";
  const Output o = shell(rota_command() + " section '" + kCus15 + "' --json --no-plots -o " + quoted(out) +
                         " >/dev/full");
  EXPECT_EQ(o.code, 1) << o.err;
  EXPECT_NE(o.err.find(kStdoutFull), std::string::npos) << o.err;
  EXPECT_FALSE(fs::exists(out));
  for (const auto& e : fs::directory_iterator(dir_))
    EXPECT_EQ(e.path().filename().string().rfind("out.tmp-", 0), std::string::npos) << "left over: " << e.path();
}

// An output file that cannot be written whole (here past the file-size limit, as on a full disk)
// is named with the system's reason; nothing of the run is left.
TEST_F(OutputFailures, AFileThatCannotBeWrittenIsNamedWithTheReason) {
  const fs::path out = dir_ / "out";
  // 64 blocks of 512 bytes: the tables on stdout fit, the mesh's node table (about 200 kB) does not
  const Output o = shell("ulimit -f 64; " + rota_command() + " section '" + kCus15 + "' --no-plots -o " + quoted(out));
  EXPECT_EQ(o.code, 1) << o.err;
  EXPECT_NE(o.err.find("error: cannot write "), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("cus15_nodes.csv: File too large"), std::string::npos) << o.err;
  EXPECT_FALSE(fs::exists(out));
  for (const auto& e : fs::directory_iterator(dir_))
    EXPECT_EQ(e.path().filename().string().rfind("out.tmp-", 0), std::string::npos) << "left over: " << e.path();
}

// A read-only directory stops writes of everyone but root: as root the program runs as the user
// nobody (setpriv), where that is possible; otherwise the test is skipped.
TEST_F(OutputFailures, AReadOnlyOutputDirectoryIsRefusedBeforeTheRun) {
  const fs::path ro = dir_ / "ro";
  fs::create_directories(ro);
  fs::permissions(ro, fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read | fs::perms::group_exec |
                          fs::perms::others_read | fs::perms::others_exec);
  const std::string as = ::geteuid() == 0 ? "setpriv --reuid=65534 --regid=65534 --clear-groups " : "";
  if (shell(as + "test -w " + quoted(ro)).code == 0) GTEST_SKIP() << "a mode of 0555 does not stop writes here";
  const std::string c = write("bar.yaml", kBar);
  Output o = shell(as + rota_command() + " section " + c + " --no-plots -o " + quoted(ro));
  EXPECT_EQ(o.code, 1) << o.err;
  EXPECT_NE(o.err.find("error: cannot write into the output directory " + ro.string() + ": Permission denied"),
            std::string::npos)
      << o.err;
  EXPECT_EQ(o.out, "") << "nothing computed";
  // a directory to be created in a read-only one
  o = shell(as + rota_command() + " section " + c + " --no-plots -o " + quoted(ro / "out"));
  EXPECT_EQ(o.code, 1) << o.err;
  EXPECT_NE(o.err.find("error: cannot create the output directory " + (ro / "out").string() + ": Permission denied"),
            std::string::npos)
      << o.err;
  EXPECT_TRUE(fs::is_empty(ro));
}

TEST_F(OutputFailures, AnOutputPathThatIsAFileIsRefused) {
  const std::string c = write("bar.yaml", kBar);
  const std::string file = write("taken", "a file\n");
  const Output o = rota("section " + c + " -o " + file);
  EXPECT_EQ(o.code, 1) << o.err;
  EXPECT_NE(o.err.find("error: the output path " + (dir_ / "taken").string() + " exists and is not a directory"),
            std::string::npos)
      << o.err;
  EXPECT_EQ(slurp(dir_ / "taken"), "a file\n");
}

// --about far beyond the section would give matrices of NaNs: refused as the option's error.
TEST_F(OutputFailures, AReferencePointFarFromTheSectionIsAnInputError) {
  const Output o = rota("section '" + kCus15 + "' --about 1e308,1e308 --json");
  EXPECT_EQ(o.code, 2) << o.err;
  EXPECT_NE(o.err.find("error: --about 1e308,1e308: the reference point [1e+308, 1e+308] is 1.41e+308 from the "
                       "section, more than 1e+06 times its size 0.953"),
            std::string::npos)
      << o.err;
  EXPECT_EQ(o.out, "");
  // within a million section sizes the matrices are finite
  const Output near = rota("section '" + kCus15 + "' --about 5e5,0 --json");
  EXPECT_EQ(near.code, 0) << near.err;
  EXPECT_EQ(near.out.find("null"), std::string::npos);
}

// The same point in the case file is refused at its key, before anything is computed.
TEST_F(OutputFailures, AFarReferencePointInTheCaseIsRefusedAtItsKey) {
  const std::string c = write("far.yaml", replace(kBar, "material: alu}", "material: alu, reference: {point: [1e300, 0]}}"));
  const Output o = rota("section " + c + " --json");
  EXPECT_EQ(o.code, 2) << o.err;
  EXPECT_NE(o.err.find("error: " + (dir_ / "far.yaml").string() + ":6:"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("sections.bar.reference.point: the reference point [1e+300, 0] is 1e+300 from the section"),
            std::string::npos)
      << o.err;
}

// A result with a NaN that no check of the input foresaw (a modulus of 1e300 over a 10 m square
// overflows the bending stiffness) is not printed as null or -nan, nor written.
TEST_F(OutputFailures, ANonFiniteResultIsAnError) {
  const std::string c = write("huge.yaml", replace(replace(kBar, "E: 7.0e10", "E: 1.0e300"), "width: 0.1, height: 0.05",
                                                   "width: 10, height: 10"));
  const fs::path out = dir_ / "out";
  for (const std::string& extra : {std::string(" --json"), std::string(), " --no-plots -o " + quoted(out)}) {
    const Output o = rota("section " + c + extra);
    EXPECT_EQ(o.code, 1) << extra << "\n" << o.err;
    EXPECT_NE(o.err.find("error: the result has a non-finite number ("), std::string::npos) << o.err;
    EXPECT_NE(o.err.find(") at sections.bar."), std::string::npos) << o.err;
    EXPECT_EQ(o.out, "");
  }
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
