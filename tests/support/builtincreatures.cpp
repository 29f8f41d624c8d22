#include "tests/support/builtincreatures.h"

#include <QDirIterator>

namespace nereid::test {

QStringList builtInCreatures()
{
    QStringList paths;
    QDirIterator it(QStringLiteral(":/creatures"), {QStringLiteral("*.nereid")}, QDir::Files);
    while (it.hasNext())
        paths << it.next();
    paths.sort();
    return paths;
}

} // namespace nereid::test
