// SPDX-License-Identifier: GPL-3.0-or-later
#include "dextra/formats/json.h"

#include <QCoreApplication>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonParseError>

#include <cmath>

namespace dextra::json {

QString typeName(const QJsonValue &v)
{
    switch (v.type()) {
    case QJsonValue::Null: return QStringLiteral("null");
    case QJsonValue::Bool: return QStringLiteral("a boolean");
    case QJsonValue::Double: return QStringLiteral("a number");
    case QJsonValue::String: return QStringLiteral("a string");
    case QJsonValue::Array: return QStringLiteral("an array");
    case QJsonValue::Object: return QStringLiteral("an object");
    case QJsonValue::Undefined: break;
    }
    return QStringLiteral("nothing");
}

QString shown(const QJsonValue &v)
{
    if (v.isString()) {
        const QByteArray quoted = QJsonDocument(QJsonArray{v.toString().left(40)}).toJson(QJsonDocument::Compact);
        return QString::fromUtf8(quoted.mid(1, quoted.size() - 2));
    }
    if (v.isDouble())
        return QString::number(v.toDouble(), 'g', 17);
    if (v.isBool())
        return v.toBool() ? QStringLiteral("true") : QStringLiteral("false");
    if (v.isNull())
        return QStringLiteral("null");
    return v.isArray() ? QStringLiteral("an array") : QStringLiteral("an object");
}

QString lineAndColumn(const QByteArray &json, int offset)
{
    int line = 1, column = 1;
    for (int i = 0; i < offset && i < json.size(); ++i) {
        if (json.at(i) == '\n') {
            ++line;
            column = 1;
        } else {
            ++column;
        }
    }
    return QCoreApplication::translate("dextra", "line %1, column %2").arg(line).arg(column);
}

Result<QJsonObject> parseObject(const QByteArray &json, const QString &what)
{
    QJsonParseError parseError;
    const QJsonDocument doc = QJsonDocument::fromJson(json, &parseError);
    if (parseError.error != QJsonParseError::NoError)
        return Error{QCoreApplication::translate("dextra", "not valid JSON at %1: %2")
                         .arg(lineAndColumn(json, parseError.offset), parseError.errorString())};
    if (!doc.isObject())
        return Error{QCoreApplication::translate("dextra", "the file must hold one JSON object (%1)").arg(what)};
    return doc.object();
}

FieldReader::FieldReader(const QJsonObject &object, QString prefix)
    : m_object(object)
    , m_prefix(std::move(prefix))
{
}

double FieldReader::number(const char *key, std::optional<double> fallback)
{
    const QJsonValue v = m_object.value(QLatin1String(key));
    if (v.isUndefined() && fallback)
        return *fallback;
    if (v.isUndefined()) {
        fail(key, QCoreApplication::translate("dextra", "missing (a number is required)"));
        return 0;
    }
    if (!v.isDouble()) {
        fail(key, QCoreApplication::translate("dextra", "must be a number, got %1").arg(typeName(v)));
        return 0;
    }
    const double d = v.toDouble();
    if (!std::isfinite(d))
        fail(key, QCoreApplication::translate("dextra", "must be finite"));
    return d;
}

int FieldReader::integer(const char *key, int lo, int hi, std::optional<int> fallback)
{
    const QJsonValue v = m_object.value(QLatin1String(key));
    if (v.isUndefined() && fallback)
        return *fallback;
    const double d = number(key);
    if (m_error.isEmpty() && (d != std::floor(d) || d < lo || d > hi))
        fail(key, QCoreApplication::translate("dextra", "must be an integer in [%1, %2], got %3").arg(lo).arg(hi).arg(d, 0, 'g', 17));
    return m_error.isEmpty() ? static_cast<int>(d) : 0;
}

QString FieldReader::string(const char *key, std::optional<QString> fallback)
{
    const QJsonValue v = m_object.value(QLatin1String(key));
    if (v.isUndefined() && fallback)
        return *fallback;
    if (!v.isString()) {
        fail(key, v.isUndefined() ? QCoreApplication::translate("dextra", "missing (a string is required)")
                                  : QCoreApplication::translate("dextra", "must be a string, got %1").arg(typeName(v)));
        return {};
    }
    return v.toString();
}

void FieldReader::fail(const char *key, const QString &problem)
{
    if (m_error.isEmpty())
        m_error = QStringLiteral("%1%2: %3").arg(m_prefix, QLatin1String(key), problem);
}

} // namespace dextra::json
