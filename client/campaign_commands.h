#pragma once

#include "client/service_commands.h"

namespace foid::client {

/// `foid campaign start|add|show`: a campaign on a rig through foidd (docs/service.md
/// "Campaigns on a rig"). start sends a campaign spec without plant (options.spec_path), add
/// the rig's t,u,y CSV of the round played (options.data_path, options.columns) for campaign
/// options.job_id; both follow the step's job and write the next round's signal as
/// `foid realize` writes one (t_s,u) to options.out_path (default
/// campaign-ID-round-R.csv), or print the table when the campaign has ended. show prints the
/// table of the latest step done and every step's job. --json prints each as JSON. Each returns
/// the exit code (client/exit_codes.h); errors name the field and the rule.
int CampaignStartCommand(const ServiceCommandOptions& options);
int CampaignAddCommand(const ServiceCommandOptions& options);
int CampaignShowCommand(const ServiceCommandOptions& options);

}  // namespace foid::client
