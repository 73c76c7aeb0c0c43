#include "server/store/schema.h"

#include <array>
#include <string>

#include "server/store/document_codec.h"
#include "server/store/document_pieces.h"
#include "server/store/job_state.h"
#include "server/store/sqlite_statement.h"
#include "server/store/store_error.h"
#include "server/store/transaction.h"

namespace foid::store {
namespace {

// Version 0 → 1: the whole store.
//
// The big documents (spec, result, error, payload) are the last columns of their rows: SQLite
// keeps a row's leading bytes on its b-tree page and the rest in a chain of overflow pages, so
// columns placed after a large document would cost a walk down that chain on every list query.
//
// States are JobState values (0 queued, 1 running, 2 done, 3 failed, 4 cancelled).
constexpr std::string_view kCreateStore = R"sql(
PRAGMA application_id = 1718577508;  -- kApplicationId, "foid"

-- One row per accepted job.
CREATE TABLE jobs (
  id              TEXT PRIMARY KEY,         -- 16 lowercase hex characters chosen by foidd
  seq             INTEGER NOT NULL UNIQUE,  -- submission order 1, 2, ...: the FIFO key
  request_id      TEXT NOT NULL UNIQUE,     -- client-chosen; resubmitting it returns this row
  client_id       TEXT NOT NULL,            -- who submitted
  kind            TEXT NOT NULL,            -- simulate | identify | design | experiment
  state           INTEGER NOT NULL CHECK (state BETWEEN 0 AND 4),
  message         TEXT NOT NULL DEFAULT '', -- latest human-readable progress line
  progress        REAL NOT NULL DEFAULT 0   -- units_done / units_total; 1 when done
                  CHECK (progress BETWEEN 0 AND 1),
  created_at      REAL NOT NULL,            -- unix seconds (UTC) when accepted
  started_at      REAL,                     -- when a unit was first claimed
  finished_at     REAL,                     -- when it became done, failed or cancelled
  attempts        INTEGER NOT NULL DEFAULT 0,  -- times it went from queued to running
  alpha           REAL,                     -- the plant's fractional order, when it has one
  objective       TEXT NOT NULL DEFAULT '', -- '' | min-power | A | D | E
  power_bound_min REAL,                     -- the power bound δ, or the sweep's range
  power_bound_max REAL,                     --   [min, max]; a single δ has min = max
  time_limit_s    REAL NOT NULL DEFAULT 0,  -- 0 = none
  units_total     INTEGER NOT NULL CHECK (units_total >= 1),
  units_done      INTEGER NOT NULL DEFAULT 0 CHECK (units_done BETWEEN 0 AND units_total),
  spec            TEXT NOT NULL,            -- the job spec as submitted (JSON)
  result          TEXT,                     -- the result document (JSON), once set
  error           TEXT,                     -- {"field", "rule"} (JSON) of a failed or cancelled job
  CHECK ((power_bound_min IS NULL) = (power_bound_max IS NULL)),
  CHECK (power_bound_min <= power_bound_max)
);

-- The independently executed pieces of a job (one or more per job), in the order their results
-- are assembled.
CREATE TABLE job_units (
  job_id     TEXT NOT NULL REFERENCES jobs (id),
  unit_index INTEGER NOT NULL CHECK (unit_index >= 0),  -- 0, 1, ... within the job
  job_seq    INTEGER NOT NULL,              -- copy of jobs.seq (immutable), for job_units_queued
  state      INTEGER NOT NULL CHECK (state BETWEEN 0 AND 4),
  attempts   INTEGER NOT NULL DEFAULT 0,    -- times a worker claimed it
  payload    TEXT NOT NULL,                 -- the unit's input (JSON)
  result     TEXT,                          -- the unit's output (JSON), once done
  PRIMARY KEY (job_id, unit_index)
);

-- Lists and counts: equality on the first column, newest first by (created_at, seq).
CREATE INDEX jobs_by_state     ON jobs (state, created_at, seq);
CREATE INDEX jobs_by_kind      ON jobs (kind, created_at, seq);
CREATE INDEX jobs_by_objective ON jobs (objective, created_at, seq);
CREATE INDEX jobs_by_created   ON jobs (created_at, seq);
CREATE INDEX jobs_by_alpha     ON jobs (alpha);

-- The work queue: only queued units, in claim order. ClaimNextUnit reads its first entry. The
-- literal 0 (JobState::kQueued) must stay a literal in the queries that use it: SQLite uses a
-- partial index only when the query's WHERE visibly implies the index's.
CREATE INDEX job_units_queued ON job_units (job_seq, unit_index) WHERE state = 0;
)sql";

// Version 1 → 2: results and unit outputs move into document_pieces (document_pieces.h), cut
// into BLOB pieces of kStoredPieceBytes, so that no row holds an unbounded value; the old
// columns go. Byte offsets on BLOBs make the cut exact whatever the text's encoding.
static_assert(kStoredPieceBytes == 1048576, "the migration below cuts at 1048576 bytes");
static_assert(kJobResultDocument == -1, "the migration below stores results as document -1");
constexpr std::string_view kDocumentPieces = R"sql(
CREATE TABLE document_pieces (
  job_id   TEXT NOT NULL REFERENCES jobs (id),
  document INTEGER NOT NULL CHECK (document >= -1),  -- -1 the job's result, k >= 0 unit k's output
  piece    INTEGER NOT NULL CHECK (piece >= 0),      -- 0, 1, ...: concatenated in this order
  bytes    BLOB NOT NULL,                            -- at most 1 MiB (kStoredPieceBytes)
  PRIMARY KEY (job_id, document, piece)
);

WITH RECURSIVE cut (job_id, document, piece, bytes) AS (
  SELECT id, -1, 0, CAST(result AS BLOB) FROM jobs WHERE length(result) > 0
  UNION ALL
  SELECT job_id, unit_index, 0, CAST(result AS BLOB) FROM job_units WHERE length(result) > 0
  UNION ALL
  SELECT job_id, document, piece + 1, bytes FROM cut WHERE (piece + 1) * 1048576 < length(bytes)
)
INSERT INTO document_pieces (job_id, document, piece, bytes)
  SELECT job_id, document, piece, substr(bytes, piece * 1048576 + 1, 1048576) FROM cut;

ALTER TABLE jobs DROP COLUMN result;
ALTER TABLE job_units DROP COLUMN result;
)sql";

// Version 2 → 3: the parts of spread experiments (docs/service.md "Several daemons"). The units a part
// covers are running here while a peer runs them; a part that is placed (state 0) keeps them
// out of RequeueInterrupted, so a restarted coordinator waits for the peer instead of running
// them again. States: 0 placed, 2 done (outputs stored as the units'), 3 taken back (run here
// after the peer was lost or refused it), 4 cancelled with its parent.
constexpr std::string_view kJobParts = R"sql(
CREATE TABLE job_parts (
  job_id     TEXT NOT NULL REFERENCES jobs (id),
  part_index INTEGER NOT NULL CHECK (part_index >= 0),
  first_unit INTEGER NOT NULL CHECK (first_unit >= 0),
  unit_count INTEGER NOT NULL CHECK (unit_count >= 1),
  daemon     TEXT NOT NULL,                 -- the peer that holds it
  peer_job   TEXT NOT NULL DEFAULT '',      -- its job id there, once the peer accepted it
  state      INTEGER NOT NULL DEFAULT 0 CHECK (state IN (0, 2, 3, 4)),
  PRIMARY KEY (job_id, part_index)
);
CREATE INDEX job_parts_placed ON job_parts (job_id) WHERE state = 0;
)sql";

// Version 3 → 4: the daemon's id, kept with its jobs. It was derived at every start from the
// host name and the database path, so a daemon in a new container (a new host name) on the
// same volume answered for its jobs under another id (docker/test.sh caught it: the result
// read back after the restart named another daemon). The file is the daemon: its first id
// stays with it (StoredDaemonId::Adopt).
constexpr std::string_view kDaemonIdentity = R"sql(
CREATE TABLE daemon_identity (
  singleton INTEGER PRIMARY KEY CHECK (singleton = 0),
  id        TEXT NOT NULL
);
)sql";

// Version 4 → 5: the number of jobs in each state, kept by triggers. StoredJobs::Counts (every
// health request, and the daemon's announcement of its load every 0.25 s) ran a GROUP BY over
// every job ever accepted: 41-49 ms at 10^6 jobs, measured with the sqlite3 shell on this
// index, growing with the history. The triggers follow every write to jobs.state, whatever
// statement makes it, in the same transaction.
constexpr std::string_view kJobStateCounts = R"sql(
CREATE TABLE job_state_counts (
  state INTEGER PRIMARY KEY CHECK (state BETWEEN 0 AND 4),
  jobs  INTEGER NOT NULL CHECK (jobs >= 0)
);
INSERT INTO job_state_counts (state, jobs)
  SELECT value, (SELECT count(*) FROM jobs WHERE jobs.state = value)
  FROM (SELECT 0 AS value UNION ALL SELECT 1 UNION ALL SELECT 2 UNION ALL SELECT 3
        UNION ALL SELECT 4);
CREATE TRIGGER jobs_count_insert AFTER INSERT ON jobs BEGIN
  UPDATE job_state_counts SET jobs = jobs + 1 WHERE state = NEW.state;
END;
CREATE TRIGGER jobs_count_update AFTER UPDATE OF state ON jobs WHEN OLD.state <> NEW.state BEGIN
  UPDATE job_state_counts SET jobs = jobs - 1 WHERE state = OLD.state;
  UPDATE job_state_counts SET jobs = jobs + 1 WHERE state = NEW.state;
END;
CREATE TRIGGER jobs_count_delete AFTER DELETE ON jobs BEGIN
  UPDATE job_state_counts SET jobs = jobs - 1 WHERE state = OLD.state;
END;
)sql";

// Version 5 → 6: compressed documents (document_codec.h). Each piece gets its encoding
// (PieceEncoding: 0 the text itself, 1 a zstd frame) and its text's length, placed before the
// bytes so that a document's length is summed without reading its overflow pages; the table is
// rebuilt for that order, its pieces copied as they are (encoding 0). The outputs of the units of
// finished jobs are not copied: a job's result is assembled from them once, when its last unit
// is done, and nothing reads them after (StoredJobs::Finish now removes them). From this version
// jobs.spec, too, may hold a BLOB, one zstd frame of the spec's text (job_rows.h, StoredSpec);
// a TEXT value is the text itself, as every row before.
static_assert(static_cast<int>(PieceEncoding::kText) == 0 &&
                  static_cast<int>(PieceEncoding::kZstd) == 1,
              "the migration below stores these encodings");
constexpr std::string_view kCompressedDocuments = R"sql(
CREATE TABLE document_pieces_v6 (
  job_id     TEXT NOT NULL REFERENCES jobs (id),
  document   INTEGER NOT NULL CHECK (document >= -1),  -- -1 the job's result, k >= 0 unit k's output
  piece      INTEGER NOT NULL CHECK (piece >= 0),      -- 0, 1, ...: concatenated in this order
  encoding   INTEGER NOT NULL CHECK (encoding IN (0, 1)),  -- 0 the text, 1 zstd (PieceEncoding)
  text_bytes INTEGER NOT NULL CHECK (text_bytes BETWEEN 1 AND 1048576),  -- the text's length
  bytes      BLOB NOT NULL,                            -- the piece as encoded
  PRIMARY KEY (job_id, document, piece)
);
INSERT INTO document_pieces_v6 (job_id, document, piece, encoding, text_bytes, bytes)
  SELECT job_id, document, piece, 0, length(bytes), bytes FROM document_pieces
  WHERE document = -1 OR job_id IN (SELECT id FROM jobs WHERE state IN (0, 1));
DROP TABLE document_pieces;
ALTER TABLE document_pieces_v6 RENAME TO document_pieces;
)sql";

// Version 6 → 7: a finished job is its row and its result. The rows of its units go (nothing
// reads them once the result is written; StoredJobs::Finish removes them from now on), and the
// jobs' indices are kept for the queries that need them, measured on 10^5 finished jobs
// (foid_store_size_bench, foid_store_query_bench; bench/results.md "Storage"):
// - jobs_by_state held every job, though the done ones, nearly all, are looked up by state only
//   in a list, which finds them at once walking jobs_by_created newest first (its count walks
//   every row, as the unfiltered `foid list` does). jobs_not_done holds the others: queued
//   and running (the start-up, peer reconciliation) and failed and cancelled (`foid list
//   --status failed`), few in a working history.
// - jobs_by_objective and jobs_by_alpha are gone (44 bytes a job): such a query walks
//   jobs_by_created the same way, which was faster where alpha matched (45 against 173 ms: the
//   alpha index made it sort every match) and slower where nothing matches (about 0.1 s at
//   10^5 jobs, against 0.01 ms).
// The literal states must stay literals in the queries that use jobs_not_done (job_filter.cc,
// stored_jobs.cc): SQLite uses a partial index only when the query's WHERE visibly implies
// its own, here when it names one of these states.
static_assert(static_cast<int>(JobState::kDone) == 2, "the index below leaves out this state");
constexpr std::string_view kLeanFinishedJobs = R"sql(
DELETE FROM job_units WHERE job_id IN (SELECT id FROM jobs WHERE state IN (2, 3, 4));
DROP INDEX jobs_by_state;
DROP INDEX jobs_by_objective;
DROP INDEX jobs_by_alpha;
CREATE INDEX jobs_not_done ON jobs (state, created_at, seq)
  WHERE state = 0 OR state = 1 OR state = 3 OR state = 4;
)sql";

// Version 7 → 8: campaigns on a rig (stored_campaigns.h). A campaign is the list of its
// campaign jobs, one per step; the jobs hold the specs and results, so a step row is three
// short values. No foreign key to jobs: pruning a step's job must not fail or silently take the
// row with it (the daemon then says the step is gone rather than continue from an earlier one).
constexpr std::string_view kCampaignSteps = R"sql(
CREATE TABLE campaign_steps (
  campaign_id TEXT NOT NULL,                    -- the id of the campaign's step-0 job
  step        INTEGER NOT NULL CHECK (step >= 0),  -- 0: start; k: after the data of round k
  job_id      TEXT NOT NULL,                    -- the campaign job of this step
  PRIMARY KEY (campaign_id, step)
) WITHOUT ROWID;
)sql";

constexpr std::array<std::string_view, 8> kMigrations = {
    kCreateStore,    kDocumentPieces,      kJobParts,         kDaemonIdentity,
    kJobStateCounts, kCompressedDocuments, kLeanFinishedJobs, kCampaignSteps};

int ReadPragmaInt(SqliteDatabase& database, std::string_view pragma) {
  Statement statement(database, "PRAGMA " + std::string(pragma));
  if (!statement.Step()) throw StoreError("PRAGMA " + std::string(pragma) + ": returned no row");
  return statement.ColumnInt(0);
}

bool HasSchemaObjects(SqliteDatabase& database) {
  Statement statement(database, "SELECT 1 FROM sqlite_schema LIMIT 1");
  return statement.Step();
}

void RequireFoidDatabaseAt(SqliteDatabase& database, int version) {
  const int application_id = ReadPragmaInt(database, "application_id");
  const bool fresh = application_id == 0 && version == 0 && !HasSchemaObjects(database);
  if (!fresh && application_id != kApplicationId) {
    throw StoreError(
        "database " + database.path() + " is not a foid job database (application_id " +
        std::to_string(application_id) + ", user_version " + std::to_string(version) + ")");
  }
}

void RequireNotNewer(int version, int supported) {
  if (version > supported) {
    throw StoreError("database schema version " + std::to_string(version) +
                     " is newer than this foidd (" + std::to_string(supported) + ")");
  }
}

}  // namespace

std::span<const std::string_view> Migrations() { return kMigrations; }

void RequireFoidDatabase(SqliteDatabase& database) {
  RequireFoidDatabaseAt(database, SchemaVersion(database));
}

int CurrentSchemaVersion() { return static_cast<int>(kMigrations.size()); }

int SchemaVersion(SqliteDatabase& database) { return ReadPragmaInt(database, "user_version"); }

void MigrateSchema(SqliteDatabase& database) {
  RequireFoidDatabase(database);
  // A new file takes the auto_vacuum mode before its first table (docs/service.md
  // "Retention").
  if (SchemaVersion(database) == 0 && !HasSchemaObjects(database)) {
    database.Execute("PRAGMA auto_vacuum = INCREMENTAL");
  }
  const int before = SchemaVersion(database);
  ApplyMigrations(database, Migrations());
  RequireIncrementalVacuum(database);
  // A step that removed rows (6 → 7: the finished jobs' units, 17 MB of 142 on 10^5 small jobs)
  // leaves their pages free: handed back to the file system, as a prune does.
  if (before < CurrentSchemaVersion()) database.Execute("PRAGMA incremental_vacuum");
}

void RequireIncrementalVacuum(SqliteDatabase& database) {
  // auto_vacuum keeps, for every page, where it may move to, so that PRAGMA
  // incremental_vacuum can hand free pages back to the file system (StoredJobs::Prune). A file
  // that has tables takes the mode only by being rebuilt.
  constexpr int kIncremental = 2;
  if (ReadPragmaInt(database, "auto_vacuum") == kIncremental) return;
  database.Execute("PRAGMA auto_vacuum = INCREMENTAL");
  database.Execute("VACUUM");
}

void ApplyMigrations(SqliteDatabase& database, std::span<const std::string_view> migrations) {
  const int target = static_cast<int>(migrations.size());
  // The usual case, an up-to-date file, needs no write lock.
  const int initial = SchemaVersion(database);
  RequireFoidDatabaseAt(database, initial);
  RequireNotNewer(initial, target);
  while (true) {
    Transaction transaction(database);
    const int version = SchemaVersion(database);
    RequireNotNewer(version, target);
    if (version == target) return;  // nothing written: the rollback is a no-op
    database.Execute(migrations[static_cast<std::size_t>(version)]);
    // PRAGMA takes no bound parameters; the value is our own integer.
    database.Execute("PRAGMA user_version = " + std::to_string(version + 1));
    transaction.Commit();
  }
}

}  // namespace foid::store
