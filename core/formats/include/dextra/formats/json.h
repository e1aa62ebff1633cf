// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "dextra/common/result.h"

#include <QByteArray>
#include <QJsonObject>
#include <QJsonValue>
#include <QString>

#include <optional>

/// What every JSON format reads the same way, with errors that name the field, the value and
/// the limit.
namespace dextra::json {

/// "a number", "a string", … for "must be a number, got a string".
QString typeName(const QJsonValue &v);
/// A value as a message shows it: strings quoted and escaped as JSON (a newline inside must not
/// break a one-line error) and cut at 40 characters, numbers in full.
QString shown(const QJsonValue &v);
/// "line L, column C" of a byte offset, for a parse error.
QString lineAndColumn(const QByteArray &json, int offset);
/// The document's one object; the error says where the JSON broke, or that it is no object
/// (`what`: "a dextra-design parameter set").
Result<QJsonObject> parseObject(const QByteArray &json, const QString &what);

/**
 * Reads the fields of one JSON object, remembering the first problem with its field path
 * (`prefix` + key, e.g. "motors[1].min_step"). A fallback makes a field optional.
 */
class FieldReader
{
public:
    FieldReader(const QJsonObject &object, QString prefix);

    double number(const char *key, std::optional<double> fallback = std::nullopt);
    int integer(const char *key, int lo, int hi, std::optional<int> fallback = std::nullopt);
    QString string(const char *key, std::optional<QString> fallback = std::nullopt);

    void fail(const char *key, const QString &problem);
    const QString &error() const { return m_error; }
    bool ok() const { return m_error.isEmpty(); }

private:
    const QJsonObject &m_object;
    QString m_prefix;
    QString m_error;
};

} // namespace dextra::json
