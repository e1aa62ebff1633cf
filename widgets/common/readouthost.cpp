// SPDX-License-Identifier: GPL-3.0-or-later
#include "common/readouthost.h"

#include <QEvent>
#include <QLabel>

#include <algorithm>

namespace dextra {

ReadoutHost::ReadoutHost(QLabel *label, QWidget *parent)
    : QWidget(parent)
    , m_label(label)
{
    const bool hidden = m_label->testAttribute(Qt::WA_WState_ExplicitShowHide) && m_label->isHidden();
    m_label->setParent(this);
    m_label->move(0, 0);
    m_label->setVisible(!hidden);
    if (hidden)
        hide();
    m_label->installEventFilter(this);
    setSizePolicy(m_label->sizePolicy());
    // A selectable label lays its text out in a QTextDocument and repaints itself two or three
    // times after each change. Selectable only while the pointer is over it (or text is
    // selected), it draws as a plain label while a drag elsewhere changes it.
    m_interaction = m_label->textInteractionFlags();
    m_label->setTextInteractionFlags(Qt::NoTextInteraction);
}

QSize ReadoutHost::minimumSizeHint() const
{
    const QSize own = m_label->minimumSizeHint().expandedTo(m_label->minimumSize());
    return {std::max(own.width(), m_widest), own.height()};
}

QSize ReadoutHost::sizeHint() const
{
    const QSize own = m_label->sizeHint().expandedTo(m_label->minimumSize());
    return own.expandedTo(minimumSizeHint());
}

bool ReadoutHost::hasHeightForWidth() const
{
    return m_label->hasHeightForWidth();
}

int ReadoutHost::heightForWidth(int width) const
{
    return std::max(m_label->heightForWidth(width), m_label->minimumHeight());
}

QSize ReadoutHost::needed() const
{
    // Word-wrapped: only the number of lines decides (the minimum width, the longest word, costs
    // three text layouts to know; the layout still asks for it whenever it runs).
    if (m_label->hasHeightForWidth())
        return {0, heightForWidth(width())};
    return m_label->sizeHint().expandedTo(m_label->minimumSize());
}

bool ReadoutHost::event(QEvent *event)
{
    // The label has no layout to tell, so Qt posts its geometry change to the host.
    if (event->type() == QEvent::LayoutRequest) {
        const QSize now = needed();
        if (now.width() > width() || now.height() != m_fitted.height()) {
            m_widest = std::max(m_widest, now.width());
            m_fitted = now;
            updateGeometry();
        }
        return true;
    }
    return QWidget::event(event);
}

bool ReadoutHost::eventFilter(QObject *watched, QEvent *event)
{
    if (watched == m_label) {
        switch (event->type()) {
        case QEvent::ShowToParent:
            setVisible(true);
            break;
        case QEvent::HideToParent:
            setVisible(false);
            break;
        case QEvent::Enter:
            m_label->setTextInteractionFlags(m_interaction);
            break;
        case QEvent::Leave:
            if (!m_label->hasSelectedText())
                m_label->setTextInteractionFlags(Qt::NoTextInteraction);
            break;
        default:
            break;
        }
    }
    return QWidget::eventFilter(watched, event);
}

void ReadoutHost::resizeEvent(QResizeEvent *event)
{
    QWidget::resizeEvent(event);
    m_label->setGeometry(rect());
    m_fitted = needed();
}

} // namespace dextra
