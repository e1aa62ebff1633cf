// SPDX-License-Identifier: GPL-3.0-or-later
#include "play/symboldisplay.h"

#include <QPainter>
#include <QPainterPath>

#include <algorithm>

namespace dextra {

namespace {

/// A stylised hand in a unit box (0…1): palm plus the fingers that are extended.
void paintHand(QPainter &p, const QRectF &box, play::Symbol s, const QColor &color)
{
    p.save();
    p.translate(box.topLeft());
    p.scale(box.width(), box.height());
    p.setPen(Qt::NoPen);
    p.setBrush(color);
    // Palm (a fist for rock).
    p.drawRoundedRect(QRectF(0.22, 0.45, 0.56, 0.45), 0.12, 0.12);
    const auto finger = [&p](double x, double angleDeg, double length) {
        p.save();
        p.translate(x, 0.5);
        p.rotate(angleDeg);
        p.drawRoundedRect(QRectF(-0.05, -length, 0.10, length + 0.05), 0.05, 0.05);
        p.restore();
    };
    switch (s) {
    case play::Symbol::Rock:
        // Knuckles on top of the fist.
        for (int i = 0; i < 4; ++i)
            p.drawEllipse(QRectF(0.24 + 0.135 * i, 0.36, 0.14, 0.16));
        break;
    case play::Symbol::Paper:
        finger(0.30, -8, 0.36);
        finger(0.43, -3, 0.42);
        finger(0.56, 3, 0.40);
        finger(0.69, 8, 0.33);
        p.save(); // thumb
        p.translate(0.24, 0.7);
        p.rotate(-60);
        p.drawRoundedRect(QRectF(-0.05, -0.28, 0.10, 0.30), 0.05, 0.05);
        p.restore();
        break;
    case play::Symbol::Scissors:
        finger(0.40, -18, 0.42);
        finger(0.56, 18, 0.42);
        for (int i = 0; i < 2; ++i)
            p.drawEllipse(QRectF(0.52 + 0.12 * i, 0.40, 0.13, 0.14));
        break;
    }
    p.restore();
}

} // namespace

SymbolDisplay::SymbolDisplay(const QString &caption, QWidget *parent)
    : QWidget(parent)
    , m_caption(caption)
    , m_accent(palette().color(QPalette::Highlight))
{
    setAttribute(Qt::WA_OpaquePaintEvent, false);
}

void SymbolDisplay::setSymbol(std::optional<play::Symbol> s)
{
    if (s == m_symbol)
        return;
    m_symbol = s;
    update();
}

void SymbolDisplay::setDetail(const QString &text)
{
    if (text == m_detail)
        return;
    m_detail = text;
    update();
}

void SymbolDisplay::setAccent(const QColor &c)
{
    m_accent = c;
    update();
}

QString SymbolDisplay::symbolText() const
{
    if (!m_symbol)
        return tr("—");
    switch (*m_symbol) {
    case play::Symbol::Rock:
        return tr("Rock");
    case play::Symbol::Paper:
        return tr("Paper");
    case play::Symbol::Scissors:
        return tr("Scissors");
    }
    return {};
}

void SymbolDisplay::paintEvent(QPaintEvent *)
{
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    const QRectF r = rect();
    const double unit = std::min(r.width(), r.height());
    QFont captionFont = font();
    captionFont.setPointSizeF(std::max(9.0, unit / 16));
    QFont nameFont = font();
    nameFont.setPointSizeF(std::max(10.0, unit / 9));
    nameFont.setBold(true);
    const double captionH = QFontMetricsF(captionFont).height() * 1.3;
    const double nameH = QFontMetricsF(nameFont).height() * 1.2;
    const double detailH = captionH; // reserved even when empty, so neighbouring displays line up

    const double side = std::max(10.0, std::min(r.width() * 0.9, r.height() - captionH - nameH - detailH));
    // The content is centred vertically when the widget is taller than it needs.
    const double top = std::max(0.0, (r.height() - captionH - side - nameH - detailH) / 2);
    p.translate(0, top);
    p.setFont(captionFont);
    p.setPen(palette().color(QPalette::WindowText));
    p.drawText(QRectF(0, 0, r.width(), captionH), Qt::AlignCenter, m_caption);

    const QRectF box((r.width() - side) / 2, captionH, side, side);
    if (m_symbol) {
        paintHand(p, box, *m_symbol, m_accent);
    } else {
        QPen pen(palette().color(QPalette::Mid), std::max(1.0, side / 40), Qt::DashLine);
        p.setPen(pen);
        p.setBrush(Qt::NoBrush);
        p.drawEllipse(box.adjusted(side * 0.2, side * 0.2, -side * 0.2, -side * 0.2));
    }
    p.setFont(nameFont);
    p.setPen(palette().color(QPalette::WindowText));
    p.drawText(QRectF(0, captionH + side, r.width(), nameH), Qt::AlignCenter, symbolText());
    if (!m_detail.isEmpty()) {
        p.setFont(captionFont);
        p.drawText(QRectF(0, captionH + side + nameH, r.width(), detailH), Qt::AlignCenter, m_detail);
    }
}

} // namespace dextra
