//! What every numeric CSV input of the project (a measured push, a recorded rig run or
//! characteristic) shares: a header naming the columns, then one row of finite numbers per
//! line; an error names the file and its line.

/// `text` without the byte-order mark a spreadsheet may write first (Excel's "CSV UTF-8"
/// does): U+FEFF is no data, and left in it would be the start of the header's first name,
/// which then reads as the expected header and is refused as another. Every CSV input (this
/// module's and the plate's) reads its text through it.
pub fn without_bom(text: &str) -> &str {
    text.strip_prefix('\u{feff}').unwrap_or(text)
}

/// The separator a line's fields seem to have and that number of fields: the comma where it
/// splits the line (a name may hold spaces, `lever angle,effort`), else the one of `;` `:` tab
/// and space that splits it into the most non-blank fields.
fn fields(line: &str) -> (char, usize) {
    let count = |c: char| line.split(c).filter(|f| !f.trim().is_empty()).count();
    match count(',') {
        n if n > 1 => (',', n),
        _ => [',', ';', ':', '\t', ' ']
            .into_iter()
            .map(|c| (c, count(c)))
            .rev()
            .max_by_key(|&(_, n)| n)
            .expect("candidates"),
    }
}

/// The shape of a line, without quoting it (a message may reach a user who must not read the
/// file: the FMU's plate): its number of fields and their separator.
pub fn describe_fields(line: &str) -> String {
    let line = line.trim();
    let (sep, n) = fields(line);
    let shown = match sep {
        '\t' => "a tab".to_string(),
        ' ' => "spaces".to_string(),
        c => format!("'{c}'"),
    };
    match n {
        0 => "no field".into(),
        1 => format!("1 field of {} characters", line.chars().count()),
        n => format!("{n} fields separated by {shown}"),
    }
}

/// What a CSV file whose header has another separator is told.
pub const COMMAS: &str = "the file must be comma-separated, with '.' as the decimal point";

/// The header's shape ([`describe_fields`]) where its fields are separated by something other
/// than commas: a spreadsheet's export with `;` (and, likely, decimal commas).
pub fn other_separator(header: &str) -> Option<String> {
    match fields(header.trim()) {
        (sep, n) if sep != ',' && n > 1 => Some(describe_fields(header)),
        _ => None,
    }
}

/// The rows of `text` (the file `file`) as (1-based line, the values of `columns` in that
/// order), for messages about a row's meaning that name its line. The header
/// must name every column of `columns`; it may hold others, which are skipped. Blank lines are
/// skipped; every cell of a column read must be a finite number.
pub fn read(text: &str, file: &str, columns: &[&str]) -> Result<Vec<(usize, Vec<f64>)>, String> {
    let mut lines = without_bom(text)
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty());
    let (h, header) = lines
        .next()
        .ok_or_else(|| format!("{file}: file is empty"))?;
    let names: Vec<&str> = header.split(',').map(str::trim).collect();
    let index: Vec<usize> = columns
        .iter()
        .map(|c| {
            names.iter().position(|n| n == c).ok_or_else(|| {
                let other = other_separator(header)
                    .map(|shape| format!(" ({shape}: {COMMAS})"))
                    .unwrap_or_default();
                format!(
                    "{file}:{}: header must hold the columns `{}`, found `{}`{other}",
                    h + 1,
                    columns.join(","),
                    header.trim()
                )
            })
        })
        .collect::<Result<_, _>>()?;
    let mut rows = Vec::new();
    for (i, line) in lines {
        let cells: Vec<&str> = line.split(',').map(str::trim).collect();
        if cells.len() != names.len() {
            return Err(format!(
                "{file}:{}: expected {} cells, found {}",
                i + 1,
                names.len(),
                cells.len()
            ));
        }
        let row = index
            .iter()
            .map(|&k| {
                let c = cells[k];
                c.parse::<f64>()
                    .ok()
                    .filter(|v| v.is_finite())
                    .ok_or_else(|| {
                        format!(
                            "{file}:{}: {} `{c}` is not a finite number",
                            i + 1,
                            names[k]
                        )
                    })
            })
            .collect::<Result<Vec<f64>, String>>()?;
        rows.push((i + 1, row));
    }
    Ok(rows)
}

/// That column `k` (named `name`) of [`read`]'s rows increases strictly down the file, as a time
/// series' time or a spectrum's frequency does; an error names the first line that is not
/// `beyond` (after, above) the line before.
pub fn increasing(
    rows: &[(usize, Vec<f64>)],
    file: &str,
    (k, name): (usize, &str),
    beyond: &str,
) -> Result<(), String> {
    match rows.windows(2).find(|w| w[1].1[k] <= w[0].1[k]) {
        Some(w) => Err(format!(
            "{file}:{}: {name} = {} is not {beyond} the line before's {}",
            w[1].0, w[1].1[k], w[0].1[k]
        )),
        None => Ok(()),
    }
}

#[cfg(test)]
mod tests {
    use super::{increasing, read};

    #[test]
    fn a_byte_order_mark_before_the_header_is_no_part_of_it() {
        let text = "a,b\n1,2\n";
        let marked = format!("\u{feff}{text}");
        assert_eq!(
            read(&marked, "t.csv", &["a", "b"]).unwrap(),
            read(text, "t.csv", &["a", "b"]).unwrap()
        );
        // only at the start: elsewhere it is a character of a cell
        let e = read("a\n\u{feff}1\n", "t.csv", &["a"]).unwrap_err();
        assert_eq!(e, "t.csv:2: a `\u{feff}1` is not a finite number");
    }

    #[test]
    fn columns_are_read_by_name_and_bad_cells_name_the_file_and_line() {
        let text = "b,a,c\n1,2,3\n\n4,5,6\n";
        assert_eq!(
            read(text, "t.csv", &["a", "c"]).unwrap(),
            vec![(2, vec![2.0, 3.0]), (4, vec![5.0, 6.0])]
        );
        let e = read(text, "t.csv", &["a", "d"]).unwrap_err();
        assert!(
            e.starts_with("t.csv:1: header must hold the columns `a,d`"),
            "{e}"
        );
        let e = read("a\n1\nnan\n", "t.csv", &["a"]).unwrap_err();
        assert_eq!(e, "t.csv:3: a `nan` is not a finite number");
        let e = read("a,b\n1\n", "t.csv", &["a"]).unwrap_err();
        assert_eq!(e, "t.csv:2: expected 2 cells, found 1");
        assert_eq!(
            read("", "t.csv", &["a"]).unwrap_err(),
            "t.csv: file is empty"
        );
    }

    #[test]
    fn a_column_that_must_increase_names_the_first_line_that_does_not() {
        let rows = read("t,x\n0,1\n1,1\n\n1,2\n0.5,3\n", "t.csv", &["t", "x"]).unwrap();
        let e = increasing(&rows, "t.csv", (0, "t"), "after").unwrap_err();
        assert_eq!(e, "t.csv:5: t = 1 is not after the line before's 1");
        assert!(increasing(&rows[..2], "t.csv", (0, "t"), "after").is_ok());
        assert!(increasing(&rows[..1], "t.csv", (0, "t"), "after").is_ok());
    }

    #[test]
    fn a_header_with_another_separator_is_said_to_need_commas() {
        let e = read(
            "lever_angle_deg;effort_Nm;direction\n70;1,2;-1\n",
            "p.csv",
            &["a"],
        );
        assert_eq!(
            e.unwrap_err(),
            "p.csv:1: header must hold the columns `a`, found `lever_angle_deg;effort_Nm;direction` (3 fields separated by ';': the file must be comma-separated, with '.' as the decimal point)"
        );
        let e = read("time\tphi1\n", "p.csv", &["time", "phi1"]).unwrap_err();
        assert!(e.ends_with("(2 fields separated by a tab: the file must be comma-separated, with '.' as the decimal point)"), "{e}");
        // a comma-separated header that lacks a column says only that, names with spaces too
        let e = read("a,b\n", "p.csv", &["c"]).unwrap_err();
        assert_eq!(e, "p.csv:1: header must hold the columns `c`, found `a,b`");
        let e = read("lever angle deg,effort Nm\n", "p.csv", &["c"]).unwrap_err();
        assert_eq!(
            e,
            "p.csv:1: header must hold the columns `c`, found `lever angle deg,effort Nm`"
        );
    }
}
