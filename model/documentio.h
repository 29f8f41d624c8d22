#pragma once

#include "model/documentdata.h"

#include <QByteArray>
#include <QString>

#include <optional>

namespace nereid {

/// The newest file format version this program reads and writes.
inline constexpr int kFormatVersion = 1;

/// A loaded document, or the message that says where the file breaks which rule
/// (e.g. `balls[3].parents[1]: no ball has id 42`). Nothing is half-loaded.
struct LoadResult
{
    std::optional<DocumentData> document;
    QString error;
};

/// Parses and validates a document from its JSON text.
LoadResult parseDocument(const QByteArray &json);
/// Reads \a path (a file or a Qt resource such as `:/creatures/octopus.nereid`) and parses it.
LoadResult loadDocument(const QString &path);

/// The document's JSON text: fixed member order, one ball per line, shortest round-trip
/// numbers, so that saving what was loaded from a saved file gives the same bytes.
QByteArray serializeDocument(const DocumentData &document);
/// Writes the document atomically (QSaveFile): on any failure the old file is left intact and
/// \a error says what went wrong.
bool saveDocument(const DocumentData &document, const QString &path, QString *error);

} // namespace nereid
