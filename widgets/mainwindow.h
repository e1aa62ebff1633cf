// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "dextra/core/designfile.h"

#include <QMainWindow>

class QLabel;

namespace dextra {

/// The application window. This first version shows the current design and its optimal stroke.
class MainWindow : public QMainWindow
{
    Q_OBJECT

public:
    explicit MainWindow(QWidget *parent = nullptr);

    void setDocument(const DesignDocument &doc);
    const DesignDocument &document() const { return m_document; }

private:
    DesignDocument m_document;
    QLabel *m_summary = nullptr;
};

} // namespace dextra
