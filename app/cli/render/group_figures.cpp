#include "cli/render/group_figures.hpp"

#include <cstdio>
#include <set>

#include "cli/commands.hpp"

namespace rotavg::cli {

bool for_each_group_figure(
    const InputOptions& input, const std::string& output,
    const std::function<void(const InputOptions&, const std::string&)>& draw) {
  if (input.read.group_by.empty()) return false;
  const std::size_t at = output.find("{key}");
  if (at == std::string::npos)
    throw UsageError("-o " + output + ": with --group-by, give {key} in the name (out-{key}.png)");
  if (input.path == "-") throw UsageError("--group-by: a figure per group needs a file, not -");
  const io::ReadResult table = io::read_rotations(input.path, input.read);
  print_warnings(table);
  if (!table.groups) throw UsageError(table.path + ": --group-by needs a text table");
  std::vector<std::size_t> counts(table.groups->size(), 0);
  for (std::uint32_t g : table.groups->of_sample) ++counts[g];
  std::set<std::string> names;
  for (std::size_t g = 0; g < table.groups->size(); ++g) {
    const std::vector<std::string>& cells = table.groups->keys[g];
    std::string group;
    for (std::size_t k = 0; k < cells.size(); ++k) {
      if (cells[k].find_first_of(",=") != std::string::npos)
        throw UsageError("--group-by: the key " + io::key_text(*table.groups, g) +
                         " holds ',' or '=': draw it with --group");
      group += (k ? "," : "") + table.groups->columns[k] + "=" + cells[k];
    }
    const std::string path = output.substr(0, at) + io::figure_key(cells) + output.substr(at + 5);
    if (!names.insert(path).second)
      throw UsageError("--group-by: two groups give the figure " + path);
    InputOptions one = input;
    one.read.group_by.clear();
    one.read.group = group;
    if (counts[g] == 0) {
      std::fprintf(stderr, "rotavg: %s: no samples, no figure %s\n",
                   io::key_text(*table.groups, g).c_str(), path.c_str());
      continue;
    }
    draw(one, path);
  }
  return true;
}

}  // namespace rotavg::cli
