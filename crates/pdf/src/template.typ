// The layout of the hand-in PDF. crates/pdf/src/document.rs puts the book's settings in front
// of this file (as `#let symlab-settings = (…)`) and the chapters after it.

#let settings = symlab-settings

#set document(title: settings.title, author: settings.authors, date: none)
#set page(
  paper: settings.paper,
  margin: (x: 2.3cm, top: 2.6cm, bottom: 2.4cm),
)
#set text(font: "New Computer Modern", size: settings.font-size, lang: settings.language)
#set par(justify: true, leading: 0.62em, spacing: 1.1em)
#show math.equation: set text(font: "New Computer Modern Math")
// A list of aligned equations (a matrix shown entry by entry) may continue on the next page.
#show math.equation.where(block: true): set block(breakable: true)
#show raw: set text(font: "DejaVu Sans Mono", size: 0.82em)
#show link: it => {
  if type(it.dest) == str { underline(stroke: 0.4pt + luma(150), offset: 2pt, it) } else { it }
}
#set heading(numbering: none)
#show heading: set block(above: 1.5em, below: 0.9em)
#show heading.where(level: 1): set text(size: 1.7em)
#show heading.where(level: 2): set text(size: 1.35em)
#show heading.where(level: 3): set text(size: 1.12em)
#set list(indent: 0.8em)
#set enum(indent: 0.8em)
#set footnote.entry(separator: line(length: 30%, stroke: 0.5pt))

// A display formula: centred when it fits the line; otherwise set as inline math, which Typst
// breaks at relations and operators, so a long sum continues on the next line instead of running
// into the margin.
#let symlab-fit-math(body) = layout(size => {
  let natural = measure(math.equation(block: false, math.display(body.body)))
  if natural.width <= size.width {
    math.equation(block: true, body.body)
  } else {
    block(width: 100%, inset: (left: 1.5em), {
      set par(justify: false, hanging-indent: 2em)
      math.equation(block: false, body.body)
    })
  }
})

#let symlab-display-math(body) = symlab-fit-math(body)

// An engine result, optionally `label = formula`.
#let symlab-equation(label, formula) = {
  if label == none {
    symlab-fit-math(formula)
  } else {
    symlab-fit-math(math.equation(block: true, label.body + $ = $.body + formula.body))
  }
}

// A numbered display (a labelled equation): the formula centred, its number at the right margin,
// the same number the HTML page shows. A reference links to the label placed before it.
#let symlab-numbered(number, body) = grid(
  columns: (4.5em, 1fr, 4.5em),
  align: (left, center + horizon, right + horizon),
  [], body, number,
)

#let symlab-numbered-math(number, body) = symlab-numbered(number, symlab-fit-math(body))

#let symlab-numbered-equation(number, label, formula) = symlab-numbered(number, symlab-equation(label, formula))

// Text a block printed.
#let symlab-output(text) = block(
  width: 100%,
  fill: luma(246),
  stroke: (left: 2pt + luma(200)),
  inset: (x: 0.7em, y: 0.55em),
  breakable: true,
  raw(text, block: true),
)

// A self-check line of a block (`checked!`): what was compared with what, set apart from
// the prose by a tick and a green rule.
#let symlab-check(body) = block(
  width: 100%,
  stroke: (left: 2pt + rgb("#009e73")),
  inset: (left: 0.7em, y: 0.25em),
  above: 0.5em,
  below: 0.5em,
  breakable: false,
  text(size: 0.9em, fill: rgb("#1d4d3f"))[#text(font: "DejaVu Sans Mono", fill: rgb("#009e73"))[✓] #body],
)

// The error an `expect_error` block showed.
#let symlab-error(text) = block(
  width: 100%,
  fill: rgb("#fdf1ec"),
  stroke: (left: 2pt + rgb("#d55e00")),
  inset: (x: 0.7em, y: 0.55em),
  breakable: true,
  raw("error: " + text, block: true),
)

// Code of a block, or any other code of the book.
#let symlab-code(lang, text) = block(
  width: 100%,
  fill: luma(240),
  radius: 2pt,
  inset: (x: 0.7em, y: 0.6em),
  breakable: true,
  raw(text, block: true, lang: lang),
)

// Code in a table cell often has no space to break at: there a line may break after `.`, `::`
// and `,`, and before the `(` of a call with arguments (Unicode's line breaking forbids a break
// right after an opening bracket). The break is spacing too narrow to see (Typst drops spacing
// of exactly 0pt, and a zero-width space would be a character of the PDF's text), so the text,
// copied or searched, is the code as written.
#let symlab-breakable-code(it) = {
  let gap = h(0.001pt)
  show regex("(\\.|::|,)[^\\s.,:()]"): piece => {
    let clusters = piece.text.clusters()
    clusters.slice(0, -1).join() + gap + clusters.last()
  }
  show regex("[\\w!]\\([^)]"): piece => {
    let clusters = piece.text.clusters()
    clusters.first() + gap + clusters.slice(1).join()
  }
  it
}

#let symlab-table-style(columns, align, header, body) = {
  set text(size: 0.92em)
  set par(justify: false)
  show raw.where(block: false): symlab-breakable-code
  block(width: 100%, breakable: true, table(
    columns: columns,
    align: align,
    stroke: (x, y) => (
      top: if y == 0 { 0.8pt } else if y == 1 { 0.5pt } else { 0pt },
      bottom: 0.8pt + luma(120),
    ),
    inset: (x: 0.5em, y: 0.4em),
    table.header(..header.map(cell => strong(cell))),
    ..body,
  ))
}

// A table a block showed: header cells and rows of strings or math; a labelled table has a
// number ("1.5.2"), shown before its caption as in the HTML.
#let symlab-table(header, rows, caption: none, number: none) = {
  let n = calc.max(header.len(), ..rows.map(row => row.len()))
  let columns = if n > 4 { (auto,) * n } else { n }
  let body = rows.map(row => row + ([],) * (n - row.len())).flatten()
  // A figure keeps its body on one page unless told otherwise; a long table must continue on
  // the next page (its header repeats) instead of running over the page's foot.
  show figure: set block(breakable: true)
  figure(
    symlab-table-style(columns, start + horizon, header, body),
    caption: if number == none { caption } else if caption == none {
      figure.caption(separator: [], [])
    } else { caption },
    kind: table,
    supplement: if number == none { none } else { [Table] },
    numbering: if number == none { none } else { _ => number },
  )
}

// A Markdown table of the prose.
#let symlab-markdown-table(columns: 1, align: (), header: (), body: ()) = {
  let widths = if columns > 3 { (auto,) * columns } else { columns }
  symlab-table-style(widths, align, header, body)
}

// A figure a block drew: the same SVG as in HTML, as wide as the text, numbered within its
// chapter as the HTML page numbers it, after the chapter's number ("1.5.") if it has one.
#let symlab-figure(svg, caption: none, chapter: "") = figure(
  image(bytes(svg), format: "svg", width: 100%),
  caption: caption,
  numbering: n => chapter + str(n),
  supplement: [Figure],
)

// An animated figure in print: its still frames side by side, each with its time under it.
#let symlab-filmstrip(frames, caption: none, chapter: "") = figure(
  grid(
    columns: calc.min(frames.len(), 3),
    column-gutter: 0.8em,
    row-gutter: 0.8em,
    ..frames.map(frame => stack(
      spacing: 0.35em,
      image(bytes(frame.at(0)), format: "svg", width: 100%),
      align(center, text(size: 0.85em, frame.at(1))),
    )),
  ),
  caption: caption,
  numbering: n => chapter + str(n),
  supplement: [Figure],
)

#let symlab-image(path) = image(path, width: 100%)

#let symlab-admonition(title, colour, body) = block(
  width: 100%,
  stroke: (left: 2.5pt + colour),
  fill: colour.lighten(92%),
  inset: (x: 0.8em, y: 0.6em),
  breakable: true,
  [#text(fill: colour, weight: "bold", title) \ #body],
)

// Where the handout left out a figure of a solution: one step of the figure counter, so the
// figures after it keep the numbers they have in the full book.
#let symlab-figure-removed() = counter(figure.where(kind: image)).step()

// The title page.
#page(numbering: none, header: none, footer: none)[
  #v(1fr)
  #align(center)[
    #text(size: 2.3em, weight: "bold", settings.title)
    #if settings.subtitle != none {
      v(0.6em)
      text(size: 1.35em, settings.subtitle)
    }
    #v(2.2em)
    #text(size: 1.2em, settings.authors.join(", "))
    #if settings.affiliation != none {
      v(0.5em)
      text(size: 1.05em, settings.affiliation)
    }
    #v(1.4em)
    #text(size: 1.1em, settings.date)
  ]
  #v(1.4fr)
]

// The table of contents, then the chapters with page numbers and running headers.
#page(numbering: none, header: none, footer: none)[
  #outline(title: [Contents], depth: 3, indent: auto)
]

#set page(
  numbering: "1",
  header: context {
    let page-number = here().page()
    let chapter-starts = query(heading.where(level: 1).or(heading.where(level: 2))).filter(it => it.location().page() == page-number)
    if chapter-starts.len() == 0 {
      let before = query(heading.where(level: 1).or(heading.where(level: 2)).before(here()))
      if before.len() > 0 {
        set text(size: 0.85em, fill: luma(90))
        emph(settings.title)
        h(1fr)
        before.last().body
        v(-0.5em)
        line(length: 100%, stroke: 0.4pt + luma(170))
      }
    }
  },
  footer: context {
    set text(size: 0.9em)
    align(center, counter(page).display("1"))
  },
)
#counter(page).update(1)
