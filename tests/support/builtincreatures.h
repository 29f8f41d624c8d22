#pragma once

#include <QStringList>

namespace nereid::test {

/// The resource paths of every built-in creature (`:/creatures/*.nereid`), sorted. The test
/// must embed the creatures (nereid_add_resources).
QStringList builtInCreatures();

} // namespace nereid::test
