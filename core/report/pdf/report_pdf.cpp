#include "core/report/pdf/report_pdf.h"

#include "core/io/atomic_write.h"

#include <QBuffer>
#include <QImage>
#include <QPainter>
#include <QPdfWriter>
#include <QSvgRenderer>
#include <QTextDocument>
#include <QUrl>

namespace aubs::report {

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

// A cell as the PDF wraps it: the document wraps at word boundaries only (never "Recordin|gs"),
// so a long word such as a path or a SHA-256 gets break opportunities (zero-width spaces) after
// its separators and every 16 characters, or it would push the table past the page's edge.
QString cellText(const QString &text)
{
    QString out;
    int run = 0;
    for (const QChar c : text) {
        out += c;
        run = c.isSpace() ? 0 : run + 1;
        if (run >= 16 || (run > 1 && (c == QLatin1Char('/') || c == QLatin1Char('_') || c == QLatin1Char('!')))) {
            out += QChar(0x200B);
            run = 0;
        }
    }
    return out.toHtmlEscaped();
}

QString tableHtml(const report::ReportTable &t)
{
    QString h = QStringLiteral("<table border=\"0.4\" cellspacing=\"0\" cellpadding=\"2\" width=\"100%\" style=\"border-color:#bbb; font-size:7pt\"><tr>");
    for (int c = 0; c < t.header.size(); ++c)
        h += QStringLiteral("<th bgcolor=\"#eef2f6\" align=\"%1\">%2</th>")
                 .arg(size_t(c) < t.numeric.size() && t.numeric[size_t(c)] ? QStringLiteral("right") : QStringLiteral("left"),
                      t.header[c].toHtmlEscaped());
    h += QStringLiteral("</tr>");
    for (const QStringList &row : t.rows) {
        h += QStringLiteral("<tr>");
        for (int c = 0; c < row.size(); ++c) {
            const bool numeric = size_t(c) < t.numeric.size() && t.numeric[size_t(c)];
            h += QStringLiteral("<td align=\"%1\">%2</td>")
                     .arg(numeric ? QStringLiteral("right") : QStringLiteral("left"), numeric ? row[c].toHtmlEscaped() : cellText(row[c]));
        }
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
    QTextOption wrapping = text.defaultTextOption();
    wrapping.setWrapMode(QTextOption::WordWrap);
    text.setDefaultTextOption(wrapping);
    // Image sizes in the document are CSS pixels (1/96 inch).
    const double textWidthPx =
        (writer.pageLayout().paintRect(QPageLayout::Point).width() - 2 * kPrintMarginPoints) * 96.0 / 72.0;
    QString html = QStringLiteral("<h1 style=\"font-size:16pt\">%1</h1><p style=\"color:#666\">%2</p>")
                       .arg(doc.title.toHtmlEscaped(), doc.subtitle.toHtmlEscaped());
    int figure = 0;
    auto figureHtml = [&](const ReportFigure &f, double widthShare) {
        const QImage image = renderSvg(f.svg);
        const QString name = QStringLiteral("figure:%1").arg(figure++);
        text.addResource(QTextDocument::ImageResource, QUrl(name), image);
        const double width = textWidthPx * widthShare * 0.98;
        QString h = QStringLiteral("<img src=\"%1\" width=\"%2\">").arg(name).arg(int(width));
        if (!f.caption.isEmpty())
            h += QStringLiteral("<br><span style=\"color:#555; font-size:7pt\">%1</span>").arg(f.caption.toHtmlEscaped());
        return h;
    };
    for (const ReportBlock &b : doc.blocks) {
        switch (b.kind) {
        case ReportBlock::Kind::Heading:
            html += QStringLiteral("<h%1 style=\"font-size:%3pt; color:#0b4f7c\">%2</h%1>")
                        .arg(b.level)
                        .arg(b.text.toHtmlEscaped())
                        .arg(b.level == 2 ? 12 : 10);
            break;
        case ReportBlock::Kind::Paragraph:
            html += QStringLiteral("<p>%1</p>").arg(b.text.toHtmlEscaped());
            break;
        case ReportBlock::Kind::Table:
            html += tableHtml(b.table);
            break;
        case ReportBlock::Kind::Figure:
            html += QStringLiteral("<p>%1</p>").arg(figureHtml(b.figures.front(), 1.0));
            break;
        case report::ReportBlock::Kind::FigureRow: {
            const int perLine = b.columns;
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

}  // namespace aubs::report
