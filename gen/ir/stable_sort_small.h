// stable_sort_small.h - a stable sort that allocates nothing for the short vectors of the DAG and
// the expander.
//
// std::stable_sort takes a temporary buffer from the heap on every call; the operand lists of
// sums and products and the terms of small polynomials are mostly a handful of entries, sorted
// thousands of times per model, where insertion sort is as fast and needs no buffer.
#ifndef EOMGEN_STABLE_SORT_SMALL_H
#define EOMGEN_STABLE_SORT_SMALL_H

#include <algorithm>
#include <iterator>
#include <utility>

namespace eomgen {

template <class It, class Less>
void stable_sort_small(It first, It last, Less less)
{
    if (last - first > 32) {
        std::stable_sort(first, last, less);
        return;
    }
    for (It i = first; i != last; ++i) {
        if (i == first || !less(*i, *std::prev(i))) continue;
        auto moving = std::move(*i);
        It j = i;
        for (; j != first && less(moving, *std::prev(j)); --j) *j = std::move(*std::prev(j));
        *j = std::move(moving);
    }
}

}  // namespace eomgen

#endif
