// SPDX-License-Identifier: GPL-3.0-or-later
#include "dextra/formats/file.h"

#include <QCoreApplication>
#include <QFile>
#include <QSaveFile>

namespace dextra {

Status writeFileAtomically(const QString &path, const QByteArray &bytes)
{
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        return Error{QCoreApplication::translate("dextra", "%1: cannot write (%2)").arg(path, file.errorString())};
    if (file.write(bytes) != bytes.size()) {
        const QString why = file.errorString();
        file.cancelWriting();
        return Error{QCoreApplication::translate("dextra", "%1: write failed (%2)").arg(path, why)};
    }
    if (!file.commit())
        return Error{QCoreApplication::translate("dextra", "%1: could not finish writing (%2)").arg(path, file.errorString())};
    return Ok{};
}

Result<QByteArray> readFileLimited(const QString &path, qint64 limit, const QString &what)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return Error{QCoreApplication::translate("dextra", "%1: cannot open (%2)").arg(path, file.errorString())};
    if (file.size() > limit)
        return Error{QCoreApplication::translate("dextra", "%1: %2 bytes is too large for %3 (limit %4)")
                         .arg(path).arg(file.size()).arg(what).arg(limit)};
    return file.readAll();
}

} // namespace dextra
