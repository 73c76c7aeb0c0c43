#include "server/store/stored_campaigns.h"

#include "server/store/sqlite_statement.h"
#include "server/store/transaction.h"

namespace foid::store {

bool StoredCampaigns::AddStep(const std::string& campaign_id, int step, const std::string& job_id) {
  Transaction transaction(*database_);
  Statement insert(*database_, R"sql(
      INSERT INTO campaign_steps (campaign_id, step, job_id) VALUES (:campaign, :step, :job)
      ON CONFLICT (campaign_id, step) DO NOTHING)sql");
  insert.Bind(":campaign", campaign_id).Bind(":step", step).Bind(":job", job_id);
  insert.Run();
  const bool added = database_->Changes() > 0;
  transaction.Commit();
  return added;
}

std::vector<std::string> StoredCampaigns::Steps(const std::string& campaign_id) {
  Statement select(*database_, R"sql(
      SELECT job_id FROM campaign_steps WHERE campaign_id = :campaign ORDER BY step)sql");
  select.Bind(":campaign", campaign_id);
  std::vector<std::string> jobs;
  while (select.Step()) jobs.push_back(select.ColumnText(0));
  return jobs;
}

}  // namespace foid::store
