// Face-set pairs for the smile-transfer evaluation (evaluation.h).

#include "mien/error.h"
#include "mien/evaluation.h"

namespace mien {

std::vector<SmilePair> smile_pairs(const FaceSet& set, const std::string& source, const std::string& expression) {
  std::vector<SmilePair> out;
  for (const FacePair& p : set.pairs(source, expression)) out.push_back({p.neutral->subject, p.neutral->points, p.expressive->points});
  if (out.empty())
    throw DataError(set.dir().string() + ": no subject has both a neutral and a " + expression + " record from source \"" +
                    source + "\"");
  return out;
}

}  // namespace mien
