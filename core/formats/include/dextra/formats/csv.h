// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "dextra/common/result.h"

#include <QByteArray>
#include <QByteArrayView>
#include <QList>
#include <QString>
#include <QStringList>

#include <optional>

/**
 * CSV as every table this program writes and reads it: numbers in the C locale, a value that
 * does not exist is an empty field (never "nan", never a made-up 0), text fields quoted with
 * their quotes doubled, '#' lines for metadata.
 */
namespace dextra::csv {

/// `v` with `decimals` digits after the point; empty for a non-finite value.
QByteArray fixed(double v, int decimals);
/// `v` with `digits` significant digits; empty for a non-finite value.
QByteArray general(double v, int digits = 10);
/// A text field: quoted, quotes doubled.
QByteArray quoted(const QString &text);
/// One line's fields; a quoted field may hold commas and doubled quotes.
QStringList fields(const QString &line);
/// A field as a number: an empty field is "no value" (NaN); anything else must be a finite
/// number (nullopt when it is not).
std::optional<double> numberOrEmpty(const QString &field);

/// A text file's lines without their line ends, trailing empty lines dropped; refused when it
/// holds binary data. `name` stands for the path in messages.
Result<QStringList> textLines(QByteArrayView bytes, const QString &name);
/// "NAME: line N: WHAT", how every table reader names a problem.
Error lineError(const QString &name, qsizetype line, const QString &what);

/// One table of a file: its column line and rows, each with its line number (from 1).
struct Table
{
    QStringList header;
    QList<QStringList> rows;
    QList<int> lines;
};
/**
 * Reads the table starting at lines[at], after any '#' or empty lines, up to an empty line or
 * the end, and leaves `at` there. Refused when a column of `expected` is missing or a row has
 * another number of fields than the header.
 */
Result<Table> readTable(const QStringList &lines, int &at, const QStringList &expected, const QString &name);

} // namespace dextra::csv
