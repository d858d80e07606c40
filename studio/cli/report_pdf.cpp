#include "report_pdf.h"

#include "core/io/atomic_write.h"

#include <QBuffer>
#include <QImage>
#include <QPainter>
#include <QPdfWriter>
#include <QSvgRenderer>
#include <QTextDocument>
#include <QUrl>

namespace aubs::cli {

namespace {

// Figures become images at 2.5x their nominal size: sharp in print without huge files.
QImage renderSvg(const QString &svg)
{
    QSvgRenderer renderer(svg.toUtf8());
    const QSize size = (renderer.defaultSize() * 2.5).expandedTo(QSize(1, 1));
    QImage image(size, QImage::Format_RGB32);
    image.fill(Qt::white);
    QPainter p(&image);
    renderer.render(&p);
    return image;
}

QString tableHtml(const report::ReportTable &t)
{
    QString h = QStringLiteral("<table border=\"0.4\" cellspacing=\"0\" cellpadding=\"2\" width=\"100%\" style=\"border-color:#bbb\"><tr>");
    for (int c = 0; c < t.header.size(); ++c)
        h += QStringLiteral("<th bgcolor=\"#eef2f6\" align=\"%1\">%2</th>")
                 .arg(size_t(c) < t.numeric.size() && t.numeric[size_t(c)] ? QStringLiteral("right") : QStringLiteral("left"),
                      t.header[c].toHtmlEscaped());
    h += QStringLiteral("</tr>");
    for (const QStringList &row : t.rows) {
        h += QStringLiteral("<tr>");
        for (int c = 0; c < row.size(); ++c)
            h += QStringLiteral("<td align=\"%1\">%2</td>")
                     .arg(size_t(c) < t.numeric.size() && t.numeric[size_t(c)] ? QStringLiteral("right") : QStringLiteral("left"),
                          row[c].toHtmlEscaped());
        h += QStringLiteral("</tr>");
    }
    h += QStringLiteral("</table>");
    if (!t.caption.isEmpty())
        h += QStringLiteral("<p style=\"color:#555; font-size:7pt\">%1</p>").arg(t.caption.toHtmlEscaped());
    return h;
}

void printPdf(const report::ReportDocument &doc, QIODevice *device)
{
    QPdfWriter writer(device);
    writer.setPageSize(QPageSize(QPageSize::A4));
    // QTextDocument::print() lays an unpaginated document out inside a 2 cm margin of its own,
    // on top of the writer's: the writer gets none, and the figures are sized for the width
    // left inside those 2 cm (sized for more, they were cut at the right edge).
    writer.setPageMargins(QMarginsF(0, 0, 0, 0));
    constexpr double kPrintMarginPoints = 72.0 * 2.0 / 2.54;
    writer.setResolution(300);
    writer.setTitle(doc.title);
    writer.setCreator(QStringLiteral("aubs " AUBS_VERSION));

    QTextDocument text;
    QFont font(QStringLiteral("Helvetica"));
    font.setPointSizeF(8);
    text.setDefaultFont(font);
    // Image sizes in the document are CSS pixels (1/96 inch).
    const double textWidthPx =
        (writer.pageLayout().paintRect(QPageLayout::Point).width() - 2 * kPrintMarginPoints) * 96.0 / 72.0;
    QString html = QStringLiteral("<h1 style=\"font-size:16pt\">%1</h1><p style=\"color:#666\">%2</p>")
                       .arg(doc.title.toHtmlEscaped(), doc.subtitle.toHtmlEscaped());
    int figure = 0;
    auto figureHtml = [&](const report::ReportFigure &f, double widthShare) {
        const QImage image = renderSvg(f.svg);
        const QString name = QStringLiteral("figure:%1").arg(figure++);
        text.addResource(QTextDocument::ImageResource, QUrl(name), image);
        const double width = textWidthPx * widthShare * 0.98;
        QString h = QStringLiteral("<img src=\"%1\" width=\"%2\">").arg(name).arg(int(width));
        if (!f.caption.isEmpty())
            h += QStringLiteral("<br><span style=\"color:#555; font-size:7pt\">%1</span>").arg(f.caption.toHtmlEscaped());
        return h;
    };
    for (const report::ReportBlock &b : doc.blocks) {
        switch (b.kind) {
        case report::ReportBlock::Kind::Heading:
            html += QStringLiteral("<h%1 style=\"font-size:%3pt; color:#0b4f7c\">%2</h%1>")
                        .arg(b.level)
                        .arg(b.text.toHtmlEscaped())
                        .arg(b.level == 2 ? 12 : 10);
            break;
        case report::ReportBlock::Kind::Paragraph:
            html += QStringLiteral("<p>%1</p>").arg(b.text.toHtmlEscaped());
            break;
        case report::ReportBlock::Kind::Table:
            html += tableHtml(b.table);
            break;
        case report::ReportBlock::Kind::Figure:
            html += QStringLiteral("<p>%1</p>").arg(figureHtml(b.figures.front(), 1.0));
            break;
        case report::ReportBlock::Kind::FigureRow: {
            // Two per line; a row of three bar charts keeps three across (they are narrow).
            const int perLine = b.figures.size() >= 3 && b.figures.size() % 3 == 0 ? 3 : 2;
            html += QStringLiteral("<table width=\"100%\" cellspacing=\"0\" cellpadding=\"0\">");
            for (size_t i = 0; i < b.figures.size(); i += size_t(perLine)) {
                html += QStringLiteral("<tr>");
                for (size_t j = i; j < std::min(b.figures.size(), i + size_t(perLine)); ++j)
                    html += QStringLiteral("<td valign=\"top\">%1</td>").arg(figureHtml(b.figures[j], 1.0 / perLine));
                html += QStringLiteral("</tr>");
            }
            html += QStringLiteral("</table>");
            break;
        }
        }
    }
    text.setHtml(html);
    text.print(&writer);
}

}  // namespace

void writeReportPdf(const report::ReportDocument &doc, const QString &path)
{
    // Drawn in memory, then written by the one atomic writer: a full disk leaves no partial PDF.
    QBuffer pdf;
    pdf.open(QIODevice::WriteOnly);
    printPdf(doc, &pdf);
    writeFileAtomically(path, pdf.data());
}

}  // namespace aubs::cli
