// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QByteArray>
#include <QString>

/// "FF FF 01 02 01 FB" → bytes (the notation of docs/protocol.md §8).
inline QByteArray hex(const char *spaced)
{
    return QByteArray::fromHex(QByteArray(spaced).replace(' ', ""));
}

inline std::string spaced(const QByteArray &bytes)
{
    return bytes.toHex(' ').toUpper().toStdString();
}
