#include "cli/file_kinds.hpp"

#include <vector>

#include "throwkit/brt/brt_schema.hpp"
#include "throwkit/flip/flipset_schema.hpp"
#include "throwkit/hedgehog/hedgehog_schema.hpp"
#include "throwkit/query/throwset.hpp"
#include "throwkit/trajectory/trajectory_schema.hpp"

namespace throwkit::cli {

const tkb::Schema* schema_of_kind(const std::string& kind) {
  static const std::vector<const tkb::Schema*> all = {&brt::schema(), &hedgehog_schema(), &flipset_schema(),
                                                      &query::throwset_schema(), &trajectory::trajectory_schema()};
  for (const tkb::Schema* s : all)
    if (s->kind == kind) return s;
  return nullptr;
}

}  // namespace throwkit::cli
