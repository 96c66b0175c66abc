//! The fixed 80-column layout of an IGES 5.3 file: the section letter in column 73 (S, G, D,
//! P, T), the directory entries (two lines of ten 8-column fields each) and each entity's
//! parameter data lines (columns 1-64, the entry's back pointer in 66-72).

use crate::error::{ImportError, Result};
use crate::limits::MAX_IGES_ENTRIES;

/// Whether `head` starts like an IGES file: an 80-column first line of the Start section.
pub fn looks_like_iges(head: &[u8]) -> bool {
    let line = head.split(|&b| b == b'\n').next().unwrap_or(&[]);
    let line = line.strip_suffix(b"\r").unwrap_or(line);
    line.len() == 80
        && line[72] == b'S'
        && line[73..].iter().all(|b| b.is_ascii_digit() || *b == b' ')
}

/// The sections of a file, each a list of its lines' 72 data columns.
pub struct Sections<'a> {
    pub global: Vec<&'a str>,
    pub directory: Vec<&'a str>,
    pub parameters: Vec<&'a str>,
}

/// One directory entry, the fields the import uses.
#[derive(Clone, Copy, Debug)]
pub struct DirectoryEntry {
    /// Its sequence number (the odd line number of its first line).
    pub number: usize,
    pub entity_type: i64,
    /// The first parameter data line (1-based sequence number in the P section).
    pub parameter_line: usize,
    /// The directory entry of its transformation matrix, or 0.
    pub transform: usize,
    pub parameter_lines: usize,
}

impl DirectoryEntry {
    pub fn label(&self) -> String {
        format!(
            "directory entry {} (type {})",
            self.number, self.entity_type
        )
    }
}

/// Splits the file into sections, checking the layout.
pub fn sections(text: &str) -> Result<Sections<'_>> {
    let mut s = Sections {
        global: Vec::new(),
        directory: Vec::new(),
        parameters: Vec::new(),
    };
    let mut terminated = false;
    for (n, line) in text.lines().enumerate() {
        let line = line.trim_end_matches('\r');
        if line.is_empty() && terminated {
            continue;
        }
        // Columns are bytes only in ASCII: any other character would put the fields' columns
        // (and the slicing at them) off.
        if let Some((column, c)) = line.chars().enumerate().find(|(_, c)| !c.is_ascii()) {
            return Err(ImportError::Syntax {
                line: n + 1,
                reason: format!(
                    "column {} is `{c}`, not ASCII (IGES is 80-column ASCII text)",
                    column + 1
                ),
            });
        }
        if line.len() != 80 {
            if line.len() < 73 {
                return Err(if n > 0 && !terminated {
                    ImportError::Truncated(format!(
                        "line {} has {} columns, not 80",
                        n + 1,
                        line.len()
                    ))
                } else {
                    ImportError::NotFormat {
                        format: "IGES",
                        reason: format!("line {} has {} columns, not 80", n + 1, line.len()),
                    }
                });
            }
            return Err(ImportError::Syntax {
                line: n + 1,
                reason: format!("has {} columns, not 80", line.len()),
            });
        }
        let data = &line[..72];
        match line.as_bytes()[72] {
            b'S' => {}
            b'G' => s.global.push(data),
            b'D' => {
                s.directory.push(line);
                if s.directory.len() > 2 * MAX_IGES_ENTRIES {
                    return Err(ImportError::TooMany {
                        what: "IGES directory entries",
                        limit: MAX_IGES_ENTRIES,
                    });
                }
            }
            b'P' => s.parameters.push(line),
            b'T' => terminated = true,
            b'C' | b'B' => {
                return Err(ImportError::NotFormat {
                    format: "IGES",
                    reason: "compressed and binary IGES are not supported (only the fixed 80-column ASCII form)".into(),
                })
            }
            c => {
                return Err(ImportError::Syntax {
                    line: n + 1,
                    reason: format!("column 73 is `{}`, not a section letter (S, G, D, P, T)", c as char),
                })
            }
        }
    }
    if !terminated {
        return Err(ImportError::Truncated("no Terminate (T) section".into()));
    }
    if !s.directory.len().is_multiple_of(2) {
        return Err(ImportError::Truncated(
            "the directory section has an odd number of lines".into(),
        ));
    }
    Ok(s)
}

/// Field `k` (0-based) of a directory line: an integer, blank as 0.
fn field(line: &str, k: usize, number: usize) -> Result<i64> {
    let f = line[8 * k..8 * k + 8].trim();
    if f.is_empty() {
        return Ok(0);
    }
    f.parse().map_err(|_| {
        ImportError::entity(
            format!("directory entry {number}"),
            format!("field {} is `{f}`, not an integer", k + 1),
        )
    })
}

/// The directory entries.
pub fn directory(lines: &[&str]) -> Result<Vec<DirectoryEntry>> {
    lines
        .chunks_exact(2)
        .enumerate()
        .map(|(k, pair)| {
            let number = 2 * k + 1;
            let count = |x: i64, what: &str| {
                usize::try_from(x).map_err(|_| {
                    ImportError::entity(
                        format!("directory entry {number}"),
                        format!("the {what} is {x}, not >= 0"),
                    )
                })
            };
            Ok(DirectoryEntry {
                number,
                entity_type: field(pair[0], 0, number)?,
                parameter_line: count(field(pair[0], 1, number)?, "parameter data pointer")?,
                // A negative transformation pointer would be an error; 0 means none.
                transform: count(field(pair[0], 6, number)?, "transformation matrix pointer")?,
                parameter_lines: count(field(pair[1], 3, number)?, "parameter line count")?,
            })
        })
        .collect()
}
