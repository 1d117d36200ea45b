//! Tables of text, code and formulas, shown with `show!(table)`.
//!
//! **Invariant:** every row has as many cells as the header; `row` pads short rows with empty
//! text cells and keeps extra cells, widening the header with empty cells, so nothing a block
//! computed is dropped.

use crate::typeset::Typeset;
use symlab_outputs::{Cell, Record};

/// A table with a header row, built row by row.
#[derive(Debug, Clone, PartialEq)]
pub struct Table {
    header: Vec<Cell>,
    rows: Vec<Vec<Cell>>,
    caption: Option<String>,
}

/// A value that can stand in a table cell: strings become text cells, every [`Typeset`] value a
/// formula cell.
pub trait IntoCell {
    /// The cell.
    fn into_cell(self) -> Cell;
}

impl IntoCell for Cell {
    fn into_cell(self) -> Cell {
        self
    }
}

impl IntoCell for &str {
    fn into_cell(self) -> Cell {
        Cell::Text {
            text: self.to_string(),
        }
    }
}

impl IntoCell for String {
    fn into_cell(self) -> Cell {
        Cell::Text { text: self }
    }
}

impl IntoCell for &String {
    fn into_cell(self) -> Cell {
        Cell::Text { text: self.clone() }
    }
}

impl<T: Typeset> IntoCell for T {
    fn into_cell(self) -> Cell {
        Cell::Math {
            formula: self.typeset(),
        }
    }
}

/// Makes a cell from text or from any typeset value: `cell("Length")`, `cell(l_1)`.
pub fn cell(value: impl IntoCell) -> Cell {
    value.into_cell()
}

/// Makes a code cell, set in the code font like inline code in the prose:
/// `code_cell("diff(x.pow(2), x)?")`. In the PDF its lines may break after `.`, `::` and `,`
/// and before the `(` of a call, where a long call has no space to break at.
pub fn code_cell(code: impl Into<String>) -> Cell {
    Cell::Code { code: code.into() }
}

impl Table {
    /// A table with the given header cells and no rows.
    pub fn new<C: IntoCell>(header: impl IntoIterator<Item = C>) -> Table {
        Table {
            header: header.into_iter().map(IntoCell::into_cell).collect(),
            rows: Vec::new(),
            caption: None,
        }
    }

    /// Appends a row.
    pub fn row(&mut self, cells: impl IntoIterator<Item = Cell>) -> &mut Table {
        let mut row: Vec<Cell> = cells.into_iter().collect();
        while row.len() < self.header.len() {
            row.push(Cell::Text {
                text: String::new(),
            });
        }
        while self.header.len() < row.len() {
            self.header.push(Cell::Text {
                text: String::new(),
            });
            for earlier in &mut self.rows {
                earlier.push(Cell::Text {
                    text: String::new(),
                });
            }
        }
        self.rows.push(row);
        self
    }

    /// Sets the caption shown under the table.
    pub fn caption(&mut self, caption: impl Into<String>) -> &mut Table {
        self.caption = Some(caption.into());
        self
    }

    /// Number of body rows.
    pub fn n_rows(&self) -> usize {
        self.rows.len()
    }

    /// The record that shows this table.
    pub fn to_record(&self) -> Record {
        Record::Table {
            header: self.header.clone(),
            rows: self.rows.clone(),
            caption: self.caption.clone(),
            reference_label: None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn code_cells_keep_their_code_as_written() {
        let mut table = Table::new(["call"]);
        table.row([code_cell("diff(x.pow(2), x)?")]);
        let Record::Table { rows, .. } = table.to_record() else {
            panic!("a table shows as a table record");
        };
        assert_eq!(
            rows[0][0],
            Cell::Code {
                code: "diff(x.pow(2), x)?".to_string()
            }
        );
    }

    #[test]
    fn rows_are_padded_and_the_header_widens_for_long_rows() {
        let mut table = Table::new(["a", "b"]);
        table.row([cell("only one")]);
        table.row([cell(1), cell(2), cell(3)]);
        let Record::Table { header, rows, .. } = table.to_record() else {
            panic!("a table shows as a table record");
        };
        assert_eq!(header.len(), 3);
        assert!(rows.iter().all(|row| row.len() == 3));
        assert_eq!(
            rows[0][1],
            Cell::Text {
                text: String::new()
            }
        );
    }
}
