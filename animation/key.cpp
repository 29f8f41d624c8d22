#include "animation/key.h"

#include <array>
#include <utility>

namespace nereid {

namespace {

template<typename Enum, std::size_t N>
using NameTable = std::array<std::pair<Enum, const char *>, N>;

constexpr NameTable<Interpolation, 4> interpolationNames{{
    {Interpolation::Constant, "constant"},
    {Interpolation::Linear, "linear"},
    {Interpolation::CatmullRom, "catmull-rom"},
    {Interpolation::Bezier, "bezier"},
}};

constexpr NameTable<HandleType, 5> handleTypeNames{{
    {HandleType::AutoClamped, "auto-clamped"},
    {HandleType::Auto, "auto"},
    {HandleType::Vector, "vector"},
    {HandleType::Aligned, "aligned"},
    {HandleType::Free, "free"},
}};

constexpr NameTable<Extrapolation, 2> extrapolationNames{{
    {Extrapolation::Constant, "constant"},
    {Extrapolation::Cycle, "cycle"},
}};

template<typename Enum, std::size_t N>
const char *nameOf(const NameTable<Enum, N> &table, Enum value)
{
    for (const auto &[e, name] : table) {
        if (e == value)
            return name;
    }
    return "";
}

template<typename Enum, std::size_t N>
std::optional<Enum> fromName(const NameTable<Enum, N> &table, std::string_view name)
{
    for (const auto &[e, n] : table) {
        if (name == n)
            return e;
    }
    return std::nullopt;
}

} // namespace

const char *interpolationName(Interpolation interp)
{
    return nameOf(interpolationNames, interp);
}

std::optional<Interpolation> interpolationFromName(std::string_view name)
{
    return fromName(interpolationNames, name);
}

const char *handleTypeName(HandleType type)
{
    return nameOf(handleTypeNames, type);
}

std::optional<HandleType> handleTypeFromName(std::string_view name)
{
    return fromName(handleTypeNames, name);
}

const char *extrapolationName(Extrapolation extrapolation)
{
    return nameOf(extrapolationNames, extrapolation);
}

std::optional<Extrapolation> extrapolationFromName(std::string_view name)
{
    return fromName(extrapolationNames, name);
}

} // namespace nereid
