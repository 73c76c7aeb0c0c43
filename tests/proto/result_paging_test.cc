// The one result-paging loop (proto/result_paging.h) against a page server made here: a
// document cut into pages at chosen byte boundaries, as server/result_pages.cc cuts it, and
// page sequences that break each rule the loop checks.

#include "proto/result_paging.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace foid::transport {
namespace {

using nlohmann::json;
using Outcome = FetchedResult::Outcome;

// Serves `text` in pages of `page_bytes` (the last one shorter), recording the offsets asked.
struct PageServer {
  std::string text;
  std::size_t page_bytes;
  std::vector<std::int64_t> asked;

  json Page(std::int64_t offset) const {
    const std::string piece = text.substr(std::size_t(offset), page_bytes);
    return {{"job", "j"},
            {"page",
             {{"offset", offset},
              {"next_offset", offset + std::int64_t(piece.size())},
              {"bytes", std::int64_t(text.size())},
              {"text", piece}}}};
  }
  ResultPageCall Call() {
    return [this](std::int64_t offset) -> std::optional<json> {
      asked.push_back(offset);
      return Page(offset);
    };
  }
};

// A document of exactly `length` bytes of JSON text.
std::string DocumentOf(std::size_t length) {
  const std::string frame = R"({"x":""})";
  return R"({"x":")" + std::string(length - frame.size(), 'a') + R"("})";
}

TEST(ResultPaging, AnUnpagedBodyIsTheDocument) {
  const json body = {{"job", "j"}, {"status", "done"}};
  const FetchedResult fetched = FetchResultPages([&](std::int64_t) { return body; });
  EXPECT_EQ(fetched.outcome, Outcome::kComplete);
  EXPECT_EQ(fetched.document, body);
}

TEST(ResultPaging, PagesAreJoinedAtEveryBoundary) {
  // Pages that end exactly at the end, one byte before it and one byte after a boundary;
  // one page of the whole; pages of one byte.
  for (const std::size_t length : {std::size_t{40}, std::size_t{41}, std::size_t{39}}) {
    for (const std::size_t page_bytes : {std::size_t{10}, length, std::size_t{1}}) {
      PageServer server{DocumentOf(length), page_bytes, {}};
      const FetchedResult fetched = FetchResultPages(server.Call());
      ASSERT_EQ(fetched.outcome, Outcome::kComplete) << length << "/" << page_bytes << fetched.rule;
      EXPECT_EQ(fetched.document, json::parse(server.text));
      // Offsets asked: 0 (no offset), then each next_offset up to the last page's start.
      const std::size_t pages = (length + page_bytes - 1) / page_bytes;
      ASSERT_EQ(server.asked.size(), pages);
      for (std::size_t i = 0; i < pages; ++i) EXPECT_EQ(server.asked[i], std::int64_t(i * page_bytes));
    }
  }
}

TEST(ResultPaging, AMissingPageAssemblesNothing) {
  PageServer server{DocumentOf(30), 10, {}};
  const FetchedResult fetched = FetchResultPages([&](std::int64_t offset) -> std::optional<json> {
    if (offset == 20) return std::nullopt;  // the third page's request gets no result
    return server.Page(offset);
  });
  EXPECT_EQ(fetched.outcome, Outcome::kNoReply);
  EXPECT_TRUE(fetched.document.is_null());
  EXPECT_EQ(FetchResultPages([](std::int64_t) { return std::nullopt; }).outcome, Outcome::kNoReply);
}

// The rule a sequence breaks when `edit` changes the page served at byte `at`.
std::string BrokenRule(std::int64_t at, const std::function<void(json&)>& edit,
                       std::int64_t max_bytes = 1000) {
  PageServer server{DocumentOf(30), 10, {}};
  const FetchedResult fetched = FetchResultPages(
      [&](std::int64_t offset) -> std::optional<json> {
        json body = server.Page(offset);
        if (offset == at) edit(body["page"]);
        return body;
      },
      max_bytes);
  EXPECT_EQ(fetched.outcome, Outcome::kBroken) << fetched.document.dump();
  return fetched.rule;
}

TEST(ResultPaging, APageThatDoesNotFitIsNamed) {
  EXPECT_EQ(BrokenRule(10, [](json& page) { page.erase("text"); }), "a page must carry its text");
  EXPECT_EQ(BrokenRule(10, [](json& page) { page["text"] = 7; }), "a page must carry its text");
  EXPECT_EQ(BrokenRule(10, [](json& page) { page["offset"] = 11; }),
            "the page at byte 11 does not follow byte 10");
  EXPECT_EQ(BrokenRule(10, [](json& page) { page["offset"] = "10"; }),
            "the page at byte -1 does not follow byte 10");
  EXPECT_EQ(BrokenRule(10, [](json& page) { page["next_offset"] = 21; }),
            "next_offset 21 does not match the text");
  EXPECT_EQ(BrokenRule(20, [](json& page) { page["bytes"] = 25; }),
            "next_offset 30 does not match the text");
  EXPECT_EQ(BrokenRule(0, [](json& page) { page["bytes"] = 5000; }),
            "a result of 5000 bytes is over the limit of 1000 bytes");
  // An empty page before the end: asking again at the same offset would never end.
  EXPECT_EQ(BrokenRule(10, [](json& page) {
              page["text"] = "";
              page["next_offset"] = 10;
            }),
            "a page made no progress at byte 10");
}

TEST(ResultPaging, AssembledTextThatIsNotJsonIsBroken) {
  PageServer server{R"({"x":1)", 3, {}};  // the closing brace is missing
  const FetchedResult fetched = FetchResultPages(server.Call());
  EXPECT_EQ(fetched.outcome, Outcome::kBroken);
  EXPECT_EQ(fetched.rule, "the assembled result is not JSON");
}

}  // namespace
}  // namespace foid::transport
