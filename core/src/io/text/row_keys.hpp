// The group key of each row and the rows dropped, as one part of a table
// (one thread's range) collects them; merged in file order afterwards.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "rotavg/core/io/row_groups.hpp"

namespace rotavg::io::detail {

// The key cells of one row joined by kKeySeparator (a byte no cell text holds:
// the reader refuses control bytes).
constexpr char kKeySeparator = '\x1f';

struct PartKeys {
  std::unordered_map<std::string, std::uint32_t> index;  // joined key -> local group
  std::vector<std::string> keys;                         // local groups, first appearance
  std::vector<std::uint32_t> of_row;                     // local group of each stored row
  std::vector<std::size_t> missing, invalid;             // dropped rows of each local group
  DroppedRows dropped;                                   // lines numbered within the part

  // The local group of `joined` (new ones appended).
  std::uint32_t group(const std::string& joined);
  void drop(bool invalid, long line, const std::string* joined);
};

// Appends `part` (the next part in file order; its lines shifted by
// `line_shift`) to the whole table's groups and drops.
void merge_part(PartKeys& part, long line_shift, bool keyed, RowGroups& groups,
                std::unordered_map<std::string, std::uint32_t>& index, DroppedRows& dropped);

// The groups' keys (joined -> group) split back into cells, in group order.
void split_keys(const std::unordered_map<std::string, std::uint32_t>& index, RowGroups& groups);

}  // namespace rotavg::io::detail
