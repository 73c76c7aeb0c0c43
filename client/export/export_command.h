#pragma once

#include "client/service_commands.h"

namespace foid::client {

/// `foid export JOB|RESULT.json --format csv|json|mat --out F`. `job_id` holds the source: an
/// existing file is read as a result document (`foid run --json`); anything else is a job id
/// whose result is fetched from foidd. Prints what it wrote (with --json: {"format", "files"}).
int ExportCommand(const ServiceCommandOptions& options);

}  // namespace foid::client
