#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace nereid::keylist {

// What the scalar and the quaternion channel do alike with their keys, which they keep sorted
// by frame. Key is any type with a `double frame`.

/// The index of the key within \a tolerance of \a frame, or -1.
template<typename Key>
int indexAt(const std::vector<Key> &keys, double frame, double tolerance)
{
    const auto it = std::lower_bound(keys.begin(),
                                     keys.end(),
                                     frame - tolerance,
                                     [](const Key &key, double f) { return key.frame < f; });
    if (it != keys.end() && std::abs(it->frame - frame) <= tolerance)
        return static_cast<int>(it - keys.begin());
    return -1;
}

/// Puts \a key after every key at or before its frame; returns where it went.
template<typename Key>
int insertSorted(std::vector<Key> &keys, const Key &key)
{
    const auto it = std::upper_bound(
        keys.begin(), keys.end(), key.frame, [](double f, const Key &k) { return f < k.frame; });
    // Take the position before inserting: insert() may reallocate.
    const auto index = static_cast<int>(it - keys.begin());
    keys.insert(it, key);
    return index;
}

/// True when \a index names one of \a keys.
template<typename Key>
bool isIndex(const std::vector<Key> &keys, int index)
{
    return index >= 0 && static_cast<std::size_t>(index) < keys.size();
}

} // namespace nereid::keylist
