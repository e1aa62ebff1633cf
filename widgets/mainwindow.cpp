// SPDX-License-Identifier: GPL-3.0-or-later
#include "mainwindow.h"

#include "dextra/core/sweep.h"

#include <QLabel>
#include <QLocale>

namespace dextra {

MainWindow::MainWindow(QWidget *parent)
    : QMainWindow(parent)
    , m_summary(new QLabel(this))
{
    setWindowTitle(tr("Dextra Studio"));
    m_summary->setAlignment(Qt::AlignCenter);
    m_summary->setMargin(24);
    setCentralWidget(m_summary);
    resize(720, 480);
}

void MainWindow::setDocument(const DesignDocument &doc)
{
    m_document = doc;
    const Geometry &g = doc.design.geometry;
    const QLocale locale;
    QString text = tr("R_A %1 mm   R_B %2 mm   H %3 mm   L %4 mm")
                       .arg(locale.toString(g.rA * 1e3, 'f', 1), locale.toString(g.rB * 1e3, 'f', 1),
                            locale.toString(g.h * 1e3, 'f', 1), locale.toString(g.l * 1e3, 'f', 1));
    const Result<SweepResult> result = sweep(doc.design);
    if (!result.ok()) {
        text += QLatin1Char('\n') + result.errorString();
    } else if (!result->feasible()) {
        text += QLatin1Char('\n') + result->reason;
    } else {
        const Stroke &s = result->best;
        text += QLatin1Char('\n')
                + tr("Optimal start angle %1°, stroke %2°, cos φ0 %3, J %4")
                      .arg(locale.toString(qRadiansToDegrees(s.thetaA0), 'f', 2),
                           locale.toString(qRadiansToDegrees(s.deltaThetaA), 'f', 2),
                           locale.toString(s.cosPhi0, 'f', 4), locale.toString(s.costJ, 'f', 4));
    }
    m_summary->setText(text);
}

} // namespace dextra
