#pragma once
// Merging shards: the folders of `tmprl experiment --shard I/N` runs joined into exactly the
// files one unsharded run writes.

#include <string>
#include <vector>

namespace tmprl::learning {

/// Joins shard folders into `out`. Refuses, with std::runtime_error and before writing anything,
/// when the folders hold different configs (seed included) or when some job is finished in none
/// of them.
void mergeShards(const std::vector<std::string>& dirs, const std::string& out);

}  // namespace tmprl::learning
