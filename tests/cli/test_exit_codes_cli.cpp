// Exit codes and messages of mistakes that used to pass for something else: a rotor that does not
// turn in hover and forward flight, a sweep parameter that names a number twice, an unknown command
// and the other command-line errors, a 10 MB number, numbers written as strings.
#include <gtest/gtest.h>

#include <string>

#include "cli_support.hpp"

namespace {

using namespace rota::test;

class ExitCodes : public CliTest {
 protected:
  ExitCodes() : CliTest("exit_codes") {}
};

const std::string kCommands = "schema, check, section, static, modes, fan, hover, trim, floquet, sweep, optimize";

// kFlight's rotor line, `rotor: {blades: 4, radius: 4.91, rpm: 425}`: the rpm value at column 39.
constexpr const char* kRpm = "rpm: 425}";

TEST_F(ExitCodes, ARotorAtRestIsAnInputErrorOfHoverAndForwardFlight) {
  const std::string c = write("rest.yaml", replace(kFlight, kRpm, "rpm: 0}"));
  const std::string at = "error: " + (dir_ / "rest.yaml").string() + ":3:39: rotor.rpm: is 0, but hover and forward "
                         "flight need a turning rotor";
  for (const char* command : {"hover", "trim", "floquet"}) {
    const Output o = rota(std::string(command) + " " + c);
    EXPECT_EQ(o.code, 2) << command << "\n" << o.err;
    EXPECT_NE(o.err.find(at), std::string::npos) << command << "\n" << o.err;
  }
  // the blade at rest, in vacuo: its static deflection and its modes are those of a beam
  for (const char* command : {"static", "modes"}) {
    const Output o = rota(std::string(command) + " " + c + " --json");
    EXPECT_EQ(o.code, 0) << command << "\n" << o.err;
  }
}

TEST_F(ExitCodes, ASweepParameterThatNamesANumberTwiceIsRefusedFirst) {
  const std::string strip = "'" + std::string(ROTA_EXAMPLES) + "/epps_chandra_sweep45.yaml'";
  const Output o = rota("sweep " + strip + " --param blade.tip.sweep_deg,blade.tip.sweep_deg --values 0:45:4");
  EXPECT_EQ(o.code, 2) << o.err;
  EXPECT_NE(o.err.find(": blade.tip.sweep_deg,blade.tip.sweep_deg: the terms `blade.tip.sweep_deg` and "
                       "`blade.tip.sweep_deg` of the parameter name the same number"),
            std::string::npos)
      << o.err;
  EXPECT_EQ(o.err.find("sweep 1/"), std::string::npos) << "no point was solved:\n" << o.err;
  EXPECT_EQ(o.out, "");
}

TEST_F(ExitCodes, AnUnknownCommandListsTheCommands) {
  const Output o = rota("frobnicate");
  EXPECT_EQ(o.code, 2);
  EXPECT_EQ(o.err, "error: unknown command \"frobnicate\"; the commands are: " + kCommands +
                       " (rota --help says what each does)\n");
  EXPECT_EQ(o.out, "");
}

TEST_F(ExitCodes, EveryCommandLineErrorSaysErrorAndExits2) {
  const std::string c = write("flight.yaml", kFlight);
  const Output none = rota("");
  EXPECT_EQ(none.code, 2);
  EXPECT_EQ(none.err.rfind("error: a command is required; the commands are: " + kCommands, 0), 0u) << none.err;
  for (const std::string& args : {std::string("section"), "section " + c + " --order 3", "modes " + c + " --bogus",
                                 "fan " + c + " --rpm 5:1:1", std::string("--bogus"), "sweep " + c + " --values 0:1:2"}) {
    const Output o = rota(args);
    EXPECT_EQ(o.code, 2) << args << "\n" << o.err;
    EXPECT_EQ(o.err.rfind("error: ", 0), 0u) << args << "\n" << o.err;
    EXPECT_EQ(o.err.find("\nRun with"), std::string::npos) << args << "\n" << o.err;
  }
}

// A line with a 10-million-digit number is reported with the number cut to 40 characters.
TEST_F(ExitCodes, AHugeNumberIsNotEchoedWhole) {
  const std::string digits(10'000'000, '7');
  const Output o = rota("check " + write("huge.yaml", replace(kFlight, kRpm, "rpm: " + digits + "}")));
  EXPECT_EQ(o.code, 2) << o.err.substr(0, 400);
  EXPECT_NE(o.err.find(":3:39: rotor.rpm: number " + std::string(37, '7') + "... is out of range (must be a finite "
                       "number)"),
            std::string::npos)
      << o.err.substr(0, 400);
  EXPECT_LT(o.err.size(), 400u);
}

// A number in quotes and one tagged !!str are both strings, refused alike where a number is expected.
TEST_F(ExitCodes, QuotedAndStrTaggedNumbersAreRefusedAlike) {
  for (const std::string value : {"\"425\"", "!!str 425", "'425'"}) {
    const Output o = rota("check " + write("q.yaml", replace(kFlight, kRpm, "rpm: " + value + "}")));
    EXPECT_EQ(o.code, 2) << value << "\n" << o.err;
    EXPECT_NE(o.err.find(":3:39: rotor.rpm: must be a number, got the string \"425\""), std::string::npos)
        << value << "\n" << o.err;
  }
  EXPECT_EQ(rota("check " + write("plain.yaml", kFlight)).code, 0);
}

}  // namespace
