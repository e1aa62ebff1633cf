// SPDX-License-Identifier: GPL-3.0-or-later
#include "dextra/formats/annotations.h"

#include "dextra/formats/file.h"

#include <QCoreApplication>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <cmath>

namespace dextra {

namespace {

const QString kFormat = QStringLiteral("dextra-annotations");
constexpr int kVersion = 1;
constexpr qint64 kMaxFileBytes = 16 * 1024 * 1024;

QString tr(const char *text)
{
    return QCoreApplication::translate("dextra", text);
}

} // namespace

QString annotationsPath(const QString &recordingPath)
{
    return recordingPath + QStringLiteral(".annotations.json");
}

QByteArray serializeAnnotations(const std::vector<Annotation> &annotations, const QString &recordingName)
{
    std::vector<Annotation> sorted = annotations;
    std::stable_sort(sorted.begin(), sorted.end(), [](const Annotation &a, const Annotation &b) { return a.time < b.time; });
    QJsonArray list;
    for (const Annotation &a : sorted)
        list.append(QJsonObject{{QStringLiteral("time_s"), a.time}, {QStringLiteral("text"), a.text}});
    return QJsonDocument(QJsonObject{{QStringLiteral("format"), kFormat},
                                     {QStringLiteral("version"), kVersion},
                                     {QStringLiteral("recording"), recordingName},
                                     {QStringLiteral("annotations"), list}})
        .toJson();
}

Result<std::vector<Annotation>> parseAnnotations(const QByteArray &bytes, const QString &name)
{
    QJsonParseError error;
    const QJsonDocument doc = QJsonDocument::fromJson(bytes, &error);
    if (error.error != QJsonParseError::NoError)
        return Error{tr("%1: not valid JSON at offset %2: %3").arg(name).arg(error.offset).arg(error.errorString())};
    if (!doc.isObject())
        return Error{tr("%1: the file must hold one JSON object").arg(name)};
    const QJsonObject o = doc.object();
    if (o.value(QStringLiteral("format")).toString() != kFormat)
        return Error{tr("%1: format: expected \"%2\", got \"%3\"").arg(name, kFormat, o.value(QStringLiteral("format")).toString())};
    const QJsonValue version = o.value(QStringLiteral("version"));
    if (!version.isDouble() || version.toDouble() != kVersion)
        return Error{tr("%1: version: this build reads version %2, got %3")
                         .arg(name)
                         .arg(kVersion)
                         .arg(QString::fromUtf8(QJsonDocument(QJsonArray{version}).toJson(QJsonDocument::Compact)))};
    const QJsonValue list = o.value(QStringLiteral("annotations"));
    if (!list.isArray())
        return Error{tr("%1: annotations: must be an array").arg(name)};
    std::vector<Annotation> out;
    const QJsonArray array = list.toArray();
    for (qsizetype i = 0; i < array.size(); ++i) {
        const QJsonObject a = array[i].toObject();
        const QJsonValue time = a.value(QStringLiteral("time_s"));
        const QJsonValue text = a.value(QStringLiteral("text"));
        if (!time.isDouble() || !std::isfinite(time.toDouble()))
            return Error{tr("%1: annotations[%2].time_s: must be a finite number").arg(name).arg(i)};
        if (!text.isString() || text.toString().trimmed().isEmpty())
            return Error{tr("%1: annotations[%2].text: must be a non-empty string").arg(name).arg(i)};
        if (text.toString().size() > kMaxAnnotationLength)
            return Error{tr("%1: annotations[%2].text: %3 characters, at most %4")
                             .arg(name)
                             .arg(i)
                             .arg(text.toString().size())
                             .arg(kMaxAnnotationLength)};
        out.push_back({time.toDouble(), text.toString()});
    }
    std::stable_sort(out.begin(), out.end(), [](const Annotation &a, const Annotation &b) { return a.time < b.time; });
    return out;
}

Result<std::vector<Annotation>> loadAnnotations(const QString &recordingPath)
{
    const QString path = annotationsPath(recordingPath);
    if (!QFile::exists(path))
        return std::vector<Annotation>{};
    auto bytes = readFileLimited(path, kMaxFileBytes, tr("an annotations file"));
    if (!bytes)
        return bytes.error();
    return parseAnnotations(bytes.value(), path);
}

Status saveAnnotations(const QString &recordingPath, const std::vector<Annotation> &annotations)
{
    return writeFileAtomically(annotationsPath(recordingPath),
                               serializeAnnotations(annotations, QFileInfo(recordingPath).fileName()));
}

} // namespace dextra
