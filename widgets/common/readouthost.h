// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QWidget>

class QLabel;

namespace dextra {

/**
 * Holds a read-out label whose text changes on every step of a drag (a stroke's numbers, the
 * pointer position). QLabel::setText asks the parent layout to lay out again, and that request
 * climbs to the main window: the dock or the status bar around it was laid out and repainted
 * on every mouse move. The host takes the label as its only child, without a layout, and passes
 * the request on only when the new text does not fit the room it has (wider than the host, or,
 * word-wrapped, another number of lines); otherwise only the label
 * repaints. It never shrinks sideways to a shorter text, so read-outs next to it stay put.
 * The label keeps its object name, text and flags; the host shows and hides with it.
 * GUI thread only.
 */
class ReadoutHost : public QWidget
{
    Q_OBJECT

public:
    /// Takes `label` as a child (it must not be in a layout).
    explicit ReadoutHost(QLabel *label, QWidget *parent = nullptr);

    QLabel *label() const { return m_label; }

    QSize sizeHint() const override;
    QSize minimumSizeHint() const override;
    bool hasHeightForWidth() const override;
    int heightForWidth(int width) const override;

protected:
    bool event(QEvent *event) override;
    bool eventFilter(QObject *watched, QEvent *event) override;
    void resizeEvent(QResizeEvent *event) override;

private:
    /// The room the label's text needs: its size hint, or word-wrapped, its height at the
    /// host's width.
    QSize needed() const;

    QLabel *m_label;
    QSize m_fitted;   ///< needed() when the surroundings were last laid out
    int m_widest = 0; ///< grows only: the widest any text needed
    Qt::TextInteractionFlags m_interaction; ///< the label's own, given while the pointer is over it
};

} // namespace dextra
