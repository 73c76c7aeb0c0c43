// foid's one printer of errors (client/error_printer.h): the same field and rule as text on
// stderr or as {"error": {field, rule}} on stdout, and the exit code returned.
#include "client/error_printer.h"

#include <iostream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "client/exit_codes.h"

namespace foid::client {
namespace {

using nlohmann::json;

// What a call printed on stdout and on stderr, and what it returned.
struct Printed {
  std::string out, err;
  int exit_code = -1;
};

template <class Print>
Printed Capture(Print print) {
  std::ostringstream out, err;
  std::streambuf* const old_out = std::cout.rdbuf(out.rdbuf());
  std::streambuf* const old_err = std::cerr.rdbuf(err.rdbuf());
  const int exit_code = print();
  std::cout.rdbuf(old_out);
  std::cerr.rdbuf(old_err);
  return {out.str(), err.str(), exit_code};
}

const CommandError kNotPermitted("permissions", "submit is not permitted", kExitNotPermitted);

TEST(PrintError, WritesFieldAndRuleOnStandardError) {
  const Printed printed = Capture([] { return PrintError(false, kNotPermitted); });
  EXPECT_EQ(printed.err, "foid: error: permissions: submit is not permitted\n");
  EXPECT_EQ(printed.out, "");
  EXPECT_EQ(printed.exit_code, kExitNotPermitted);
}

TEST(PrintError, WritesTheErrorDocumentOnStandardOutputWithJson) {
  const Printed printed = Capture([] { return PrintError(true, kNotPermitted); });
  EXPECT_EQ(json::parse(printed.out),
            (json{{"error", {{"field", "permissions"}, {"rule", "submit is not permitted"}}}}));
  EXPECT_EQ(printed.err, "");
  EXPECT_EQ(printed.exit_code, kExitNotPermitted);
}

// A reply's document keeps what foidd sent beside the error (a not-finished job's status).
TEST(PrintErrorDocument, PassesFoiddsDocumentThroughWithJson) {
  const json pending = {{"error", {{"field", "job"}, {"rule", "has not finished (it is running)"}}},
                        {"status", {{"state", "running"}}}};
  const Printed as_json = Capture([&] { return PrintErrorDocument(true, pending, "unavailable", 6); });
  EXPECT_EQ(json::parse(as_json.out), pending);
  EXPECT_EQ(as_json.exit_code, 6);
  const Printed as_text = Capture([&] { return PrintErrorDocument(false, pending, "unavailable", 6); });
  EXPECT_EQ(as_text.err, "foid: error: job: has not finished (it is running)\n");
  EXPECT_EQ(as_text.out, "");
}

// Whatever else answers on the domain may send no error object: the status names it.
TEST(PrintErrorDocument, NamesAReplyWithoutFieldAndRuleByItsStatus) {
  for (const json& body : {json(nullptr), json{{"error", "text"}}, json{{"error", {{"field", "f"}}}}}) {
    const Printed as_json = Capture([&] { return PrintErrorDocument(true, body, "internal-error", 3); });
    EXPECT_EQ(json::parse(as_json.out),
              (json{{"error", {{"field", "(reply)"}, {"rule", "internal-error"}}}}))
        << body;
    const Printed as_text = Capture([&] { return PrintErrorDocument(false, body, "internal-error", 3); });
    EXPECT_EQ(as_text.err, "foid: error: (reply): internal-error\n") << body;
  }
}

}  // namespace
}  // namespace foid::client
