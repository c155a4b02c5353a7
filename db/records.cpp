#include "db/records.hpp"

#include <cstdlib>

namespace autocolor::db {

const char* name_of(LearnedHow how) {
  switch (how) {
    case LearnedHow::Autonomous: return "autonomous";
    case LearnedHow::Labelled: return "labelled";
    case LearnedHow::Imported: return "imported";
    case LearnedHow::MinorRevision: return "minor_revision";
  }
  std::abort();
}

const char* name_of(PlannerModelKind kind) {
  switch (kind) {
    case PlannerModelKind::MotionError: return "mem";
    case PlannerModelKind::Feasibility: return "fm";
  }
  std::abort();
}

}  // namespace autocolor::db
