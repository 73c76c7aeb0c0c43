// The bounds and the token check of foidd's HTTP front (server/http/request_guard.h), and the
// parsing of --http and its token (server/http/http_options.h), without a socket.

#include "server/http/request_guard.h"

#include <gtest/gtest.h>

#include "core/invalid_argument.h"
#include "server/http/http_options.h"

namespace foid::server {
namespace {

TEST(RequestHead, IsCompleteAtTheEmptyLineWithinItsBound) {
  EXPECT_EQ(ClassifyRequestHead("GET / HTTP/1.1\r\nHost: x\r\n"), HeadState::kIncomplete);
  EXPECT_EQ(ClassifyRequestHead("GET / HTTP/1.1\r\nHost: x\r\n\r\n"), HeadState::kComplete);
  EXPECT_EQ(ClassifyRequestHead("GET / HTTP/1.1\r\n\r\nbody after the head"), HeadState::kComplete);
}

TEST(RequestHead, RefusesALongRequestLineOrHeadOnceItPassesTheBound) {
  const std::string line_start = "GET /" + std::string(kMaxHttpRequestLineBytes, 'a');
  EXPECT_EQ(ClassifyRequestHead(line_start), HeadState::kRequestLineTooLong);
  EXPECT_EQ(ClassifyRequestHead(line_start + " HTTP/1.1\r\n\r\n"), HeadState::kRequestLineTooLong);
  // A request line just within its bound is fine.
  const std::string fits = "GET /" + std::string(kMaxHttpRequestLineBytes - 14, 'a') + " HTTP/1.1";
  ASSERT_EQ(fits.size(), kMaxHttpRequestLineBytes);
  EXPECT_EQ(ClassifyRequestHead(fits + "\r\n\r\n"), HeadState::kComplete);
  const std::string headers = "GET / HTTP/1.1\r\n" + std::string(kMaxHttpHeadBytes, 'h');
  EXPECT_EQ(ClassifyRequestHead(headers), HeadState::kHeadTooLarge);
  // The empty line beyond the bound does not make it complete.
  EXPECT_EQ(ClassifyRequestHead(headers + "\r\n\r\n"), HeadState::kHeadTooLarge);
}

TEST(HttpToken, ComparesWholeTokensOnly) {
  EXPECT_TRUE(ConstantTimeEqual("abcdef", "abcdef"));
  EXPECT_FALSE(ConstantTimeEqual("abcdef", "abcdeg"));
  EXPECT_FALSE(ConstantTimeEqual("abcdef", "abcde"));
  EXPECT_FALSE(ConstantTimeEqual("", "a"));
  const std::string token = "0123456789abcdefXYZ";
  EXPECT_TRUE(AuthorizationCarries("Bearer " + token, token));
  EXPECT_TRUE(AuthorizationCarries("bearer  " + token + " ", token));
  EXPECT_FALSE(AuthorizationCarries("Bearer " + token.substr(1), token));
  EXPECT_FALSE(AuthorizationCarries(token, token));
  // base64("me:0123456789abcdefXYZ") and base64("me:other")
  EXPECT_TRUE(AuthorizationCarries("Basic bWU6MDEyMzQ1Njc4OWFiY2RlZlhZWg==", token));
  EXPECT_FALSE(AuthorizationCarries("Basic bWU6b3RoZXI=", token));
  EXPECT_FALSE(AuthorizationCarries("Basic !!!!", token));
}

TEST(HttpGuard, AsksForTheTokenFirstThenRefusesWritesAndBodies) {
  const std::string token = "0123456789abcdefXYZ";
  const std::string bearer = "Bearer " + token;
  EXPECT_FALSE(RefuseHttpRequest({"GET", std::nullopt, false}, ""));
  EXPECT_FALSE(RefuseHttpRequest({"HEAD", std::nullopt, false}, ""));
  EXPECT_EQ(RefuseHttpRequest({"GET", std::nullopt, false}, token)->status, 401);
  EXPECT_EQ(RefuseHttpRequest({"POST", std::nullopt, true}, token)->status, 401);
  EXPECT_FALSE(RefuseHttpRequest({"GET", bearer, false}, token));
  for (const char* method : {"POST", "PUT", "DELETE", "PATCH", "OPTIONS", "get"})
    EXPECT_EQ(RefuseHttpRequest({method, bearer, false}, token)->status, 405) << method;
  EXPECT_EQ(RefuseHttpRequest({"GET", bearer, true}, token)->status, 413);
}

TEST(HttpOptions, TakesNumericAddressesAndAPort) {
  EXPECT_EQ(ParseListenAddress("127.0.0.1:9464").host, "127.0.0.1");
  EXPECT_EQ(ParseListenAddress("127.0.0.1:9464").port, 9464);
  EXPECT_EQ(ParseListenAddress("localhost:0").host, "127.0.0.1");
  EXPECT_EQ(ParseListenAddress("[::1]:80").host, "::1");
  for (const char* bad : {"", "9464", "127.0.0.1", "127.0.0.1:", "127.0.0.1:65536", "127.0.0.1:-1",
                          "127.0.0.1:80x", "example.org:80", "[127.0.0.1]:80", "::1:80"})
    EXPECT_THROW(ParseListenAddress(bad), InvalidArgument) << bad;
  EXPECT_TRUE(IsLoopbackAddress("127.0.0.1"));
  EXPECT_TRUE(IsLoopbackAddress("127.8.9.10"));
  EXPECT_TRUE(IsLoopbackAddress("::1"));
  EXPECT_FALSE(IsLoopbackAddress("0.0.0.0"));
  EXPECT_FALSE(IsLoopbackAddress("10.0.0.1"));
  EXPECT_FALSE(IsLoopbackAddress("::"));
}

TEST(HttpOptions, AnAddressBeyondLoopbackNeedsAGoodToken) {
  EXPECT_NO_THROW(CheckHttpOptions({"127.0.0.1:0", ""}));
  EXPECT_THROW(CheckHttpOptions({"0.0.0.0:9464", ""}), InvalidArgument);
  EXPECT_NO_THROW(CheckHttpOptions({"0.0.0.0:9464", "0123456789abcdef"}));
  EXPECT_THROW(CheckHttpOptions({"127.0.0.1:0", "short"}), InvalidArgument);
  EXPECT_THROW(CheckHttpOptions({"127.0.0.1:0", "0123456789abcdef with space"}), InvalidArgument);
  EXPECT_NO_THROW(CheckHttpToken("AZaz09-._~+/0123=="));
  EXPECT_THROW(CheckHttpToken("0123456789abcdef=x"), InvalidArgument);
}

}  // namespace
}  // namespace foid::server
