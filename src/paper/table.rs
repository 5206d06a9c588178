//! A table of text cells: the figures' statistics as a value, rendered to Markdown
//! (`table.md`) here and to HTML by the gallery, so neither is parsed from the other.
//!
//! ```
//! use affine_shaders::paper::table::Table;
//! let t = Table {
//!     header: vec!["fig".into(), "ours < 5 %".into()],
//!     rows: vec![vec!["3".into(), "97.0 %".into()]],
//! };
//! assert_eq!(t.markdown(), "| fig | ours < 5 % |\n|---|---|\n| 3 | 97.0 % |\n");
//! assert_eq!(Table::from_markdown(&t.markdown()), t);
//! ```

/// Header cells and body rows; a row may be shorter than the header.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Table {
    /// The column names.
    pub header: Vec<String>,
    /// The body, one vector of cells per row.
    pub rows: Vec<Vec<String>>,
}

impl Table {
    /// The column index named `name`, if any.
    pub fn column(&self, name: &str) -> Option<usize> {
        self.header.iter().position(|h| h == name)
    }

    /// The table in GitHub Markdown: `| a | b |` lines, a `|---|` separator under
    /// the header.
    pub fn markdown(&self) -> String {
        let line = |cells: &[String]| format!("| {} |\n", cells.join(" | "));
        let mut s = line(&self.header);
        s += "|";
        s += &"---|".repeat(self.header.len());
        s += "\n";
        for row in &self.rows {
            s += &line(row);
        }
        s
    }

    /// Reads a saved Markdown table back (say `out/table.md`): the first `|` line
    /// is the header, separator rows are dropped, lines not starting with `|`
    /// (the notes under the table) are ignored.
    pub fn from_markdown(md: &str) -> Table {
        let mut lines = md
            .lines()
            .map(str::trim)
            .filter(|l| l.starts_with('|'))
            .map(|l| {
                l.trim_matches('|')
                    .split('|')
                    .map(|c| c.trim().to_string())
                    .collect::<Vec<_>>()
            });
        let header = lines.next().unwrap_or_default();
        let separator = |r: &Vec<String>| {
            r.iter()
                .all(|c| !c.is_empty() && c.chars().all(|ch| ch == '-' || ch == ':'))
        };
        let rows = lines.filter(|r| !separator(r)).collect();
        Table { header, rows }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_back_what_it_writes() {
        let t = Table {
            header: vec!["a".into(), "b".into()],
            rows: vec![
                vec!["1".into(), "2 / 3".into()],
                vec!["-".into(), "".into()],
            ],
        };
        assert_eq!(
            t.markdown(),
            "| a | b |\n|---|---|\n| 1 | 2 / 3 |\n| - |  |\n"
        );
        assert_eq!(Table::from_markdown(&t.markdown()), t);
    }

    #[test]
    fn notes_and_separators_are_not_rows() {
        let t = Table::from_markdown("note\n| a | b |\n|---|:-:|\n| 1 | 2 |\n\n| 3 | |\n");
        assert_eq!(t.header, ["a", "b"]);
        assert_eq!(t.rows, [vec!["1", "2"], vec!["3", ""]]);
        assert_eq!(Table::from_markdown(""), Table::default());
        assert_eq!(t.column("b"), Some(1));
        assert_eq!(t.column("c"), None);
    }
}
