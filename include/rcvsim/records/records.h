// The training records: the roster of trainees and every attempt they made, each with its score,
// its criteria and its report and recording, in a database: SQLite in the user's data folder by
// default, or one PostgreSQL server that every trainee station of a school writes to. An
// attempt is stored whole or not at all, and once: its id is made by the station that ran it.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "rcvsim/core/result.h"

namespace rcvsim {

/// A criterion as an attempt scored it.
struct CriterionScore {
  std::string metric;   ///< "impacts"
  std::string skill;    ///< "safety"
  double actual = 0.0;  ///< the attempt's value
  double score = 0.0;   ///< 0..100
  bool operator==(const CriterionScore&) const = default;
};

/// One attempt as the records keep it.
struct AttemptRecord {
  std::string id;             ///< a UUID made where it ran: the same attempt is stored once
  std::string trainee;        ///< who drove
  std::string course;         ///< the course's id; empty for free practice
  std::string exercise;       ///< the exercise's id in the course; empty for free practice
  std::string scenario_file;  ///< "breach.toml"
  std::string scenario_name;  ///< "Breach"
  std::string scenario_hash;  ///< of the scenario file's text as it ran (16 hex digits)
  std::string vehicle_hash;   ///< of the vehicle file's text as it ran
  std::string station;        ///< the machine it ran on
  std::string started_at;     ///< UTC, ISO 8601 ("2026-12-24T18:49:55.042Z")
  std::string ended_at;       ///< UTC, ISO 8601
  double duration_s = 0.0;    ///< simulated time (s)
  std::string result;         ///< success, failure, time-out, aborted, abandoned or stopped
  double score = 0.0;         ///< the total score (0..100)
  bool passed = false;        ///< met its exercise's standard (free practice: succeeded)
  std::vector<std::pair<std::string, double>> skills;  ///< sub-scores, by skill, where scored
  std::vector<CriterionScore> criteria;                ///< every criterion, in order
  std::string notes;                                   ///< the instructor's notes
  std::string report_json;  ///< its report.json (empty when listed without files)
  std::string recording;    ///< its run.rec (empty when listed without files)
  bool operator==(const AttemptRecord&) const = default;
};

/// A trainee on the roster.
struct TraineeRecord {
  std::string name;      ///< as signed in
  std::string added_at;  ///< UTC, ISO 8601
};

/// Which attempts to list.
struct AttemptFilter {
  std::string trainee;      ///< only theirs; empty: everyone's
  std::string course;       ///< only of this course; empty: any
  std::string id;           ///< only this one; empty: any
  bool with_files = false;  ///< with the report and the recording
};

/// The records, wherever they are kept.
class RecordStore {
 public:
  virtual ~RecordStore() = default;
  /// Where the records are, for messages.
  virtual std::string where() const = 0;
  /// Adds a trainee to the roster; one already on it is kept as it is.
  virtual Status addTrainee(const std::string& name) = 0;
  /// The roster, by name.
  virtual Result<std::vector<TraineeRecord>> trainees() = 0;
  /// Stores an attempt with its files in one transaction (its trainee added when new): all of it
  /// or nothing. An attempt already stored (the same id) is left as it is.
  virtual Status addAttempt(const AttemptRecord& attempt) = 0;
  /// The attempts that match, oldest first.
  virtual Result<std::vector<AttemptRecord>> attempts(const AttemptFilter& filter) = 0;
  /// Sets an attempt's notes.
  virtual Status setNotes(const std::string& attempt_id, const std::string& notes) = 0;
  /// Takes a trainee off the roster with every attempt of theirs.
  virtual Status deleteTrainee(const std::string& name) = 0;
  /// Attempts kept here while the server could not be reached, still to be sent (0 for a
  /// database on this machine).
  virtual size_t waiting() const { return 0; }
};

/// Opens the records at `where`, creating and migrating them: a `postgresql://` URL (with a
/// local outbox in `outbox_folder` for attempts made while the server cannot be reached), or
/// the path of a SQLite file. Errors name the place and say why.
Result<std::unique_ptr<RecordStore>> openRecords(const std::string& where,
                                                 const std::string& outbox_folder);
/// The current schema version of the records.
int recordsSchemaVersion();

/// What is wrong with a trainee's name (empty, over 64 bytes, a control character, spaces at
/// either end); empty when it is a good one.
std::string traineeNameProblem(const std::string& name);

/// A new random UUID (version 4), for an attempt's id.
std::string newUuid();
/// This machine's name, which the records keep of each attempt made on it.
std::string stationName();
/// Now in UTC as ISO 8601, to the millisecond ("2026-12-24T18:49:55.042Z").
std::string utcNow();

}  // namespace rcvsim
