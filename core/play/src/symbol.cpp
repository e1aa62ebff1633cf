// SPDX-License-Identifier: GPL-3.0-or-later
#include "dextra/play/symbol.h"

namespace dextra::play {

QString symbolName(Symbol s)
{
    switch (s) {
    case Symbol::Rock:
        return QStringLiteral("rock");
    case Symbol::Paper:
        return QStringLiteral("paper");
    case Symbol::Scissors:
        return QStringLiteral("scissors");
    }
    return {};
}

std::optional<Symbol> symbolFromName(QStringView text)
{
    const QStringView t = text.trimmed();
    for (Symbol s : kSymbols) {
        const QString name = symbolName(s);
        if (t.compare(name, Qt::CaseInsensitive) == 0 || (t.size() == 1 && t.at(0).toLower() == name.at(0)))
            return s;
    }
    return std::nullopt;
}

std::optional<Symbol> symbolFromKey(QChar key)
{
    switch (key.toLower().unicode()) {
    case u'r':
        return Symbol::Rock;
    case u'p':
        return Symbol::Paper;
    case u's':
        return Symbol::Scissors;
    default:
        return std::nullopt;
    }
}

Symbol beaterOf(Symbol s)
{
    switch (s) {
    case Symbol::Rock:
        return Symbol::Paper;
    case Symbol::Paper:
        return Symbol::Scissors;
    case Symbol::Scissors:
        return Symbol::Rock;
    }
    return Symbol::Paper;
}

Symbol beatenBy(Symbol s)
{
    // The beater of the beater: the cycle has length three.
    return beaterOf(beaterOf(s));
}

Outcome outcome(Symbol hand, Symbol human)
{
    if (hand == human)
        return Outcome::Tie;
    return hand == beaterOf(human) ? Outcome::HandWins : Outcome::HumanWins;
}

QString outcomeName(Outcome o)
{
    switch (o) {
    case Outcome::HandWins:
        return QStringLiteral("hand");
    case Outcome::Tie:
        return QStringLiteral("tie");
    case Outcome::HumanWins:
        return QStringLiteral("human");
    }
    return {};
}

char firmwareCommand(Symbol s)
{
    switch (s) {
    case Symbol::Paper:
        return '1';
    case Symbol::Scissors:
        return '2';
    case Symbol::Rock:
        return '3';
    }
    return '1';
}

std::optional<Symbol> symbolFromFirmwareCommand(char c)
{
    switch (c) {
    case '1':
        return Symbol::Paper;
    case '2':
        return Symbol::Scissors;
    case '3':
        return Symbol::Rock;
    default:
        return std::nullopt;
    }
}

HandShape shapeOf(Symbol s)
{
    switch (s) {
    case Symbol::Rock:
        return {true, true};
    case Symbol::Paper:
        return {false, false};
    case Symbol::Scissors:
        return {false, true};
    }
    return {};
}

} // namespace dextra::play
