// Ids are checked before anything is kept or logged for them, and what is logged cannot forge a line.
#include <gtest/gtest.h>

#include "momentum/transport/request_checks.hpp"

namespace momentum::server {
namespace {

using transport::idProblem;
using transport::logSafe;

TEST(RequestChecks, IdsAreBoundedAndPrintable) {
  EXPECT_EQ(idProblem("job-1/a", "request_id"), "");
  EXPECT_EQ(idProblem("", "request_id"), "request_id is empty");
  EXPECT_EQ(idProblem(std::string(129, 'x'), "client_id"), "client_id is 129 bytes long; at most 128 are allowed");
  EXPECT_EQ(idProblem(std::string(128, 'x'), "client_id"), "");
  EXPECT_NE(idProblem("a\nFORGED", "request_id"), "");
  EXPECT_NE(idProblem("a b", "request_id"), "");
  EXPECT_NE(idProblem("caf\xc3\xa9", "request_id"), "");
}

TEST(RequestChecks, LoggedTextCannotStartANewLine) {
  const std::string logged = logSafe("x\njob id=FORGED client=evil status=OK\r\x01\\");
  EXPECT_EQ(logged.find('\n'), std::string::npos);
  EXPECT_EQ(logged.find('\r'), std::string::npos);
  EXPECT_EQ(logged, "x\\njob id=FORGED client=evil status=OK\\x0d\\x01\\\\");
  EXPECT_EQ(logSafe(std::string(1000, 'a'), 10), "aaaaaaaaaa...(1000 bytes)");
}

}  // namespace
}  // namespace momentum::server
