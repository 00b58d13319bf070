// strapcal layout library: all layout of protocols and documentation sections.
// Templates only call these functions, with data escaped in Python
// (strapcal.typst_escape). Words (page, of, pass, fail, ...) come in as arguments
// from strapcal.i18n, so this file holds no language.
// Paths given to `svg-figure` are resolved against this file, which strapcal
// places at the compile root: give them relative to the root.

#let strapcal-lib-version = "1.0"

#let mono-font = "DejaVu Sans Mono"
#let body-font = "Libertinus Serif"
#let rule-color = luma(160)
#let head-fill = luma(225)
#let pass-color = rgb("#1b7a2e")
#let fail-color = rgb("#b3261e")

// The page set-up, as a show rule: `#show: protocol.with(...)`.
// A4, header with device type and serial (and title) on every page, footer
// "page i of n" on every page. `marks` (content or none): what the results file
// records about its data (simulated, edited), in red above the header of every page, one per line.
#let protocol(
  title: [],
  device-type: [],
  serial: [],
  serial-word: [S/N],
  page-word: [Page],
  of-word: [of],
  lang: "en",
  marks: none,
  doc,
) = {
  set document(title: title)
  set text(font: body-font, size: 10pt, lang: lang)
  set par(justify: false, leading: 0.6em)
  set page(
    paper: "a4",
    margin: (top: 24mm, bottom: 22mm, left: 20mm, right: 18mm),
    header: {
      set text(size: 8.5pt)
      grid(
        columns: (1fr, auto),
        align: (left + bottom, right + bottom),
        [#device-type #h(0.6em) #serial-word #serial],
        title,
      )
      v(-0.5em)
      line(length: 100%, stroke: 0.5pt + rule-color)
    },
    footer: context {
      set text(size: 8.5pt)
      line(length: 100%, stroke: 0.5pt + rule-color)
      v(-0.4em)
      align(center)[#page-word #counter(page).display() #of-word #counter(page).final().first()]
    },
    foreground: if marks != none {
      place(top + center, dy: 4mm, block(
        inset: (x: 4pt, y: 2pt), stroke: 1pt + fail-color, fill: white,
        text(size: 8.5pt, weight: "bold", fill: fail-color, marks),
      ))
    },
  )
  set heading(numbering: "1.")
  show heading.where(level: 1): it => block(above: 1.4em, below: 0.8em, text(size: 12.5pt, it))
  show heading.where(level: 2): it => block(above: 1.1em, below: 0.6em, text(size: 11pt, it))
  set table(stroke: 0.5pt + rule-color, inset: (x: 5pt, y: 3.5pt))
  doc
}

// The title block: a large title, an optional subtitle, then key-value fields.
#let title-block(title, subtitle: none, fields: ()) = {
  align(center, block(below: 1.2em, {
    text(size: 16pt, weight: "bold", title)
    if subtitle != none { linebreak(); text(size: 12pt, subtitle) }
  }))
  if fields.len() > 0 {
    grid(columns: (auto, 1fr), column-gutter: 1.2em, row-gutter: 0.55em,
      ..fields.map(((k, v)) => (text(weight: "bold", k), v)).flatten())
  }
  v(0.6em)
}

// A numbered section: heading then body. `level` 1 or 2.
#let section(title, level: 1, body) = {
  heading(level: level, title)
  body
}

// Shared table frame: header row repeated on every page, so long tables break
// across pages with their column names.
#let _table(columns, align, head, cells) = table(
  columns: columns,
  align: align,
  fill: (_, y) => if y == 0 { head-fill } else if calc.even(y) { luma(246) } else { none },
  // Headings may hyphenate: a long word (ru "Канонический") must not overflow its
  // column when a wide table squeezes the auto columns.
  table.header(repeat: true, ..head.map(h => text(weight: "bold", hyphenate: true, h))),
  ..cells,
)

// Key-value table: rows is an array of (key, value) pairs of content.
#let kv-table(rows, key-word: [], value-word: []) = {
  let cells = rows.map(((k, v)) => (k, v)).flatten()
  if key-word == [] and value-word == [] {
    table(columns: (auto, 1fr), align: (left, left),
      ..rows.map(((k, v)) => (text(weight: "bold", k), v)).flatten())
  } else {
    _table((auto, 1fr), (left, left), (key-word, value-word), cells)
  }
}

// Data table: columns is an array of header cells, rows an array of arrays of
// cells, align an array of alignments (one per column) or one alignment.
#let data-table(columns, rows, align: auto, widths: auto) = {
  let n = columns.len()
  for (i, r) in rows.enumerate() {
    assert(r.len() == n, message: "data-table row " + str(i + 1) + " has "
      + str(r.len()) + " cells, expected " + str(n))
  }
  let al = if align == auto { (left,) + (right,) * (n - 1) } else { align }
  let w = if widths == auto { (auto,) * n } else { widths }
  _table(w, al, columns, rows.flatten())
}

#let conditional-color = rgb("#a35c00")

// Pass/fail verdict: a coloured box with the word and an explanation; a
// conditional outcome (the interval ± U straddles a limit) is amber and says so;
// with nothing decided (no tolerance anywhere) the box is grey, neither pass nor fail.
#let verdict(pass, body, pass-word: [PASS], fail-word: [FAIL], conditional: false,
    decided: true) = {
  let c = if not decided { luma(90) } else if conditional { conditional-color } else if pass { pass-color } else { fail-color }
  // Sticky: the box stays on the page of the rule that follows it.
  block(width: 100%, inset: 7pt, radius: 2pt, stroke: 1pt + c, fill: c.lighten(88%), sticky: true,
    grid(columns: (auto, 1fr), column-gutter: 1em, align: horizon,
      text(weight: "bold", fill: c, size: 11pt, if pass { pass-word } else { fail-word }),
      body))
}

// A figure from an SVG file (path relative to the compile root).
#let svg-figure(path, caption: none, width: 100%) = figure(
  image(path, width: width),
  caption: caption,
)

// Monospaced hash or identifier that may break anywhere (no hyphen), so a
// 64-digit SHA-256 wraps inside a table cell instead of overflowing.
#let mono(s, size: 8pt) = text(font: mono-font, size: size,
  s.clusters().join(sym.zws))

// Approval block: signatories is an array of dictionaries with keys
// role, name, date (content). Each row has an empty signature box; its page
// and position are recorded as metadata <strapcal-signature> so the digital
// signature stamp can be placed on it.
#let approval-block(signatories, role-word: [Role], name-word: [Name],
    signature-word: [Signature], date-word: [Date], box-height: 14mm) = {
  let sig-box(i) = box(width: 100%, height: box-height, layout(size => context {
    let p = here().position()
    [#metadata((index: i, page: p.page, x: p.x.pt(), y: p.y.pt(),
      width: size.width.pt(), height: box-height.pt(),
      page-height: page.height.pt())) <strapcal-signature>]
  }))
  block(breakable: false, table(
    columns: (auto, 1fr, 1.6fr, auto),
    align: (left + horizon, left + horizon, left, left + horizon),
    fill: (_, y) => if y == 0 { head-fill } else { none },
    table.header(..(role-word, name-word, signature-word, date-word)
      .map(h => text(weight: "bold", h))),
    ..signatories.enumerate().map(((i, s)) =>
      (s.role, s.name, sig-box(i), s.date)).flatten(),
  ))
}
