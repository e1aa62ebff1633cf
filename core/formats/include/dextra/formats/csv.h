// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QByteArray>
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

} // namespace dextra::csv
