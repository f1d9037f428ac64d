#include "tcva/base/error.h"
#include "tcva/worldgen/transforms.h"

#include <sstream>
#include <stdexcept>

namespace tcva::worldgen {

World swap_classes(const World& world, const std::vector<int>& perm, const std::string& new_id) {
  const std::size_t K = world.classes().size();
  std::vector<bool> seen(K, false);
  bool ok = perm.size() == K;
  for (int p : perm) {
    if (!ok) break;
    ok = p >= 0 && static_cast<std::size_t>(p) < K && !seen[p];
    if (ok) seen[p] = true;
  }
  if (!ok) {
    std::ostringstream s;
    s << "swap_classes: [";
    for (std::size_t i = 0; i < perm.size(); ++i) s << (i ? ", " : "") << perm[i];
    s << "] is not a permutation of the " << K << " classes of world '" << world.id() << "'";
    throw Error(s.str());
  }
  WorldData d = world.data();
  for (auto& c : d.class_map) c = static_cast<std::uint8_t>(perm[c]);
  d.id = new_id;
  return World(std::move(d));
}

}  // namespace tcva::worldgen
