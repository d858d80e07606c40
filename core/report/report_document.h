#pragma once
// A report as an ordered list of blocks (headings, paragraphs, tables, figures), written as one
// self-contained HTML file here and as a PDF by the Qt Gui writer beside core
// (core/report/pdf/report_pdf.h), so both show the same content.

#include <QString>
#include <QStringList>
#include <vector>

namespace aubs::report {

struct ReportTable {
    QStringList header;
    std::vector<QStringList> rows;
    std::vector<bool> numeric;  // per column: right-aligned, tabular figures
    QString caption;
    bool collapsed = false;     // long tables fold in HTML (<details>); the PDF prints them whole
};

struct ReportFigure {
    QString svg;      // self-contained SVG (see svg_plot.h)
    QString caption;
};

struct ReportBlock {
    enum class Kind { Heading, Paragraph, Table, Figure, FigureRow };
    Kind kind = Kind::Paragraph;
    int level = 2;                      // headings: 1-3
    QString text;                       // heading text or paragraph (plain text; escaped on output)
    ReportTable table;
    std::vector<ReportFigure> figures;  // one for Figure, several side by side for FigureRow
    int columns = 1;                    // FigureRow: figures per line, each line's figures one size
};

struct ReportDocument {
    QString title;
    QString subtitle;
    std::vector<ReportBlock> blocks;

    void heading(const QString &text, int level = 2);
    void paragraph(const QString &text);
    void table(ReportTable t);
    void figure(QString svg, QString caption);
    // Figures in a grid of `columns` equal cells (0: all on one line), the same in HTML and PDF.
    void figureRow(std::vector<ReportFigure> figures, int columns = 0);
};

// One HTML file with its stylesheet inline and no external references.
QString toHtml(const ReportDocument &doc);

}  // namespace aubs::report
