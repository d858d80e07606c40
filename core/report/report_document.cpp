#include "core/report/report_document.h"

#include <algorithm>

namespace aubs::report {

void ReportDocument::heading(const QString &text, int level)
{
    ReportBlock b;
    b.kind = ReportBlock::Kind::Heading;
    b.text = text;
    b.level = level;
    blocks.push_back(std::move(b));
}

void ReportDocument::paragraph(const QString &text)
{
    ReportBlock b;
    b.kind = ReportBlock::Kind::Paragraph;
    b.text = text;
    blocks.push_back(std::move(b));
}

void ReportDocument::table(ReportTable t)
{
    ReportBlock b;
    b.kind = ReportBlock::Kind::Table;
    b.table = std::move(t);
    blocks.push_back(std::move(b));
}

void ReportDocument::figure(QString svg, QString caption)
{
    ReportBlock b;
    b.kind = ReportBlock::Kind::Figure;
    b.figures.push_back({std::move(svg), std::move(caption)});
    blocks.push_back(std::move(b));
}

void ReportDocument::figureRow(std::vector<ReportFigure> figures, int columns)
{
    ReportBlock b;
    b.kind = ReportBlock::Kind::FigureRow;
    b.columns = std::max(1, columns > 0 ? columns : int(figures.size()));
    b.figures = std::move(figures);
    blocks.push_back(std::move(b));
}

namespace {

const char *kStyle = R"(
body { font-family: "Helvetica Neue", Helvetica, Arial, sans-serif; color: #222; max-width: 1180px;
       margin: 24px auto; padding: 0 24px; line-height: 1.45; font-size: 14px; }
h1 { font-size: 26px; margin: 0 0 4px; }
.subtitle { color: #666; margin-bottom: 22px; }
h2 { font-size: 19px; border-bottom: 2px solid #0072B2; padding-bottom: 3px; margin-top: 34px; }
h3 { font-size: 15px; margin-top: 22px; }
p { margin: 8px 0; max-width: 900px; }
table { border-collapse: collapse; margin: 8px 0 4px; font-size: 12.5px; }
th, td { padding: 3px 9px; border-bottom: 1px solid #e2e2e2; text-align: left; vertical-align: top; }
th { background: #f3f6f9; border-bottom: 2px solid #c9d3dd; font-weight: 600; }
td.num, th.num { text-align: right; font-variant-numeric: tabular-nums; white-space: nowrap; }
tr:hover td { background: #fafcff; }
.caption { color: #555; font-size: 12.5px; margin: 2px 0 14px; max-width: 900px; }
figure { margin: 10px 0 18px; }
figure svg { max-width: 100%; height: auto; }
.row { display: grid; gap: 18px; align-items: start; }
.row figure { margin: 0; min-width: 0; }
@media (max-width: 760px) { .row { grid-template-columns: minmax(0, 1fr) !important; } }
details summary { cursor: pointer; color: #0072B2; margin: 6px 0; }
code, .mono { font-family: Menlo, Consolas, monospace; font-size: 12px; word-break: break-all; }
@media print { details { display: block; } h2 { break-after: avoid; } figure, table { break-inside: avoid; } }
)";

QString tableHtml(const ReportTable &t)
{
    QString h = QStringLiteral("<table>\n<tr>");
    for (int c = 0; c < t.header.size(); ++c)
        h += QStringLiteral("<th%1>%2</th>")
                 .arg(size_t(c) < t.numeric.size() && t.numeric[size_t(c)] ? QStringLiteral(" class=\"num\"") : QString(),
                      t.header[c].toHtmlEscaped());
    h += QStringLiteral("</tr>\n");
    for (const QStringList &row : t.rows) {
        h += QStringLiteral("<tr>");
        for (int c = 0; c < row.size(); ++c) {
            const bool num = size_t(c) < t.numeric.size() && t.numeric[size_t(c)];
            h += QStringLiteral("<td%1>%2</td>").arg(num ? QStringLiteral(" class=\"num\"") : QString(), row[c].toHtmlEscaped());
        }
        h += QStringLiteral("</tr>\n");
    }
    h += QStringLiteral("</table>\n");
    if (!t.caption.isEmpty())
        h += QStringLiteral("<div class=\"caption\">%1</div>\n").arg(t.caption.toHtmlEscaped());
    if (t.collapsed)
        h = QStringLiteral("<details><summary>%1 rows (click to show)</summary>\n%2</details>\n").arg(t.rows.size()).arg(h);
    return h;
}

QString figureHtml(const ReportFigure &f)
{
    QString h = QStringLiteral("<figure>\n") + f.svg;
    if (!f.caption.isEmpty())
        h += QStringLiteral("<div class=\"caption\">%1</div>\n").arg(f.caption.toHtmlEscaped());
    return h + QStringLiteral("</figure>\n");
}

}  // namespace

QString toHtml(const ReportDocument &doc)
{
    QString h = QStringLiteral("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>%1</title>\n<style>%2</style>\n</head>\n<body>\n")
                    .arg(doc.title.toHtmlEscaped(), QString::fromUtf8(kStyle));
    h += QStringLiteral("<h1>%1</h1>\n<div class=\"subtitle\">%2</div>\n").arg(doc.title.toHtmlEscaped(), doc.subtitle.toHtmlEscaped());
    for (const ReportBlock &b : doc.blocks) {
        switch (b.kind) {
        case ReportBlock::Kind::Heading:
            h += QStringLiteral("<h%1>%2</h%1>\n").arg(b.level).arg(b.text.toHtmlEscaped());
            break;
        case ReportBlock::Kind::Paragraph:
            h += QStringLiteral("<p>%1</p>\n").arg(b.text.toHtmlEscaped());
            break;
        case ReportBlock::Kind::Table:
            h += tableHtml(b.table);
            break;
        case ReportBlock::Kind::Figure:
            h += figureHtml(b.figures.front());
            break;
        case ReportBlock::Kind::FigureRow:
            // Equal grid cells: every figure of the row is drawn at one size (a flex row let the
            // one that wrapped alone grow to the full width).
            h += QStringLiteral("<div class=\"row\" style=\"grid-template-columns: repeat(%1, minmax(0, 1fr))\">\n").arg(b.columns);
            for (const ReportFigure &f : b.figures)
                h += figureHtml(f);
            h += QStringLiteral("</div>\n");
            break;
        }
    }
    return h + QStringLiteral("</body>\n</html>\n");
}

}  // namespace aubs::report
