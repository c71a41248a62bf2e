// SPDX-License-Identifier: BSD-3-Clause
#include "Distribution.h"

#include <algorithm>

namespace mrnav
{
bool Box::Contains(const std::array<long, 3>& index) const
{
  for (int c = 0; c < 3; ++c)
  {
    if (index[c] < Lo[c] || index[c] >= Hi[c])
    {
      return false;
    }
  }
  return true;
}

std::vector<Box> GatherBoxes(Processes& processes, const Box& mine)
{
  std::vector<long> corners(mine.Lo.begin(), mine.Lo.end());
  corners.insert(corners.end(), mine.Hi.begin(), mine.Hi.end());
  const std::vector<long> all = GatherAll(processes, corners);
  std::vector<Box> boxes(all.size() / 6);
  for (std::size_t r = 0; r < boxes.size(); ++r)
  {
    std::copy(all.begin() + 6 * r, all.begin() + 6 * r + 3, boxes[r].Lo.begin());
    std::copy(all.begin() + 6 * r + 3, all.begin() + 6 * r + 6, boxes[r].Hi.begin());
  }
  return boxes;
}

Box Intersection(const Box& a, const Box& b)
{
  Box box;
  for (int c = 0; c < 3; ++c)
  {
    box.Lo[c] = std::max(a.Lo[c], b.Lo[c]);
    box.Hi[c] = std::max(box.Lo[c], std::min(a.Hi[c], b.Hi[c]));
  }
  return box;
}

Box Slab(const Box& whole, int axis, int rank, int ranks)
{
  Box slab = whole;
  const long planes = whole.Size(axis);
  slab.Lo[axis] = whole.Lo[axis] + planes * rank / ranks;
  slab.Hi[axis] = whole.Lo[axis] + planes * (rank + 1) / ranks;
  return slab;
}

Box Grow(const Box& box, int axis, long planes, const Box& whole)
{
  if (box.Empty())
  {
    return box;
  }
  Box grown = box;
  grown.Lo[axis] = std::max(whole.Lo[axis], box.Lo[axis] - planes);
  grown.Hi[axis] = std::min(whole.Hi[axis], box.Hi[axis] + planes);
  return grown;
}
} // namespace mrnav
