#include "server/result_pages.h"

#include <string>

#include <gtest/gtest.h>

#include "core/invalid_argument.h"
#include "server/store/job_store.h"
#include "tests/store/store_test_support.h"

namespace foid::server {
namespace {

using nlohmann::json;

class ResultPagesTest : public ::testing::Test {
 protected:
  ResultPagesTest()
      : path_(directory_.File("jobs.sqlite")), store_(store::JobStore::Open(path_)) {}

  // A finished job whose result is `document`.
  store::JobRecord FinishedJob(const std::string& document) {
    const std::string request_id = "r" + std::to_string(++jobs_);
    const std::string id = store_.jobs().Submit(store::testing::DesignJob(request_id)).job.id;
    store_.units().ClaimNext();
    store_.units().Complete(id, 0, "{}");
    store_.jobs().Finish(id, store::JobState::kDone, document, "");
    return *store_.jobs().FindStatus(id);
  }

  store::testing::TempDirectory directory_;
  std::string path_;
  store::JobStore store_;
  int jobs_ = 0;
};

// ~7 MiB of text made of 2- and 3-byte characters and quotes (which escape to two bytes):
// page ends fall inside characters unless the pager moves them.
std::string MultibyteDocument() {
  std::string text;
  while (text.size() < 7 * (std::size_t{1} << 20)) text += "δ≥\"q\\";
  return json{{"result", {{"text", text}}}}.dump();
}

TEST_F(ResultPagesTest, PagesEndOnCharactersStayUnderTheBoundAndReassembleExactly) {
  const std::string document = MultibyteDocument();
  const store::JobRecord job = FinishedJob(document);
  std::string text;
  std::int64_t offset = 0;
  int pages = 0;
  while (true) {
    const json body =
        ResultReplyBody(store_.documents(), job, pages == 0 ? std::nullopt : std::optional(offset));
    ASSERT_TRUE(body.contains("page")) << "a 7 MiB result must be paged";
    EXPECT_LE(body.dump().size(), kMaxResultReplyBytes);  // dump() also proves valid UTF-8
    const json& page = body["page"];
    EXPECT_EQ(page["offset"], offset);
    EXPECT_EQ(page["bytes"], static_cast<std::int64_t>(document.size()));
    text += page["text"].get<std::string>();
    offset = page["next_offset"].get<std::int64_t>();
    ++pages;
    if (offset == static_cast<std::int64_t>(document.size())) break;
    ASSERT_LT(pages, 20);
  }
  EXPECT_TRUE(text == document);
  EXPECT_GE(pages, 3);
}

TEST_F(ResultPagesTest, ASmallResultIsTheDocumentItself) {
  const store::JobRecord job = FinishedJob(R"({"status":"done","result":{"x":1}})");
  EXPECT_EQ(ResultReplyBody(store_.documents(), job, std::nullopt),
            json::parse(R"({"status":"done","result":{"x":1}})"));
  // Asked for by offset, it is one page.
  const json page = ResultReplyBody(store_.documents(), job, 0)["page"];
  EXPECT_EQ(page["next_offset"], page["bytes"]);
}

TEST_F(ResultPagesTest, AnOffsetInsideACharacterOrPastTheEndNamesTheField) {
  const store::JobRecord job = FinishedJob(R"({"a":"δ"})");
  const std::int64_t inside = static_cast<std::int64_t>(std::string(R"({"a":")").size()) + 1;
  for (const std::int64_t offset : {inside, std::int64_t{-1}, std::int64_t{1000}}) {
    try {
      ResultReplyBody(store_.documents(), job, offset);
      FAIL() << "offset " << offset << " was accepted";
    } catch (const InvalidArgument& error) {
      EXPECT_EQ(error.field(), "offset");
    }
  }
}

}  // namespace
}  // namespace foid::server
