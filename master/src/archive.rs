//! A pre-check of an FMU archive before any importer extracts it: no entry may leave the
//! extraction folder (absolute paths, `..` components, drive letters, backslashes: "zip slip"),
//! and modelDescription.xml must be present and well-formed XML (the error names its line).

use std::io::Read;
use std::path::Path;

/// Why `name` is not a safe relative entry name, if it is not.
fn unsafe_name(name: &str) -> Option<&'static str> {
    if name.contains('\\') {
        return Some("contains a backslash (a Windows path separator)");
    }
    if name.contains('\0') {
        return Some("contains a NUL character");
    }
    if name.starts_with('/') {
        return Some("is an absolute path");
    }
    let b = name.as_bytes();
    if b.len() >= 2 && b[0].is_ascii_alphabetic() && b[1] == b':' {
        return Some("starts with a drive letter");
    }
    if name.split('/').any(|c| c == "..") {
        return Some("has a \"..\" component");
    }
    None
}

/// Refuse an FMU archive with an entry name that would escape the extraction folder, or whose
/// modelDescription.xml is missing or does not parse. The error names the archive and the entry
/// (or the line and column of the XML error).
pub fn check_archive(path: &Path) -> Result<(), String> {
    let shown = path.display();
    let file = std::fs::File::open(path).map_err(|e| format!("{shown}: {e}"))?;
    let mut zip = zip::ZipArchive::new(file)
        .map_err(|e| format!("{shown}: not a readable zip archive: {e}"))?;
    for name in zip.file_names() {
        if let Some(why) = unsafe_name(name) {
            return Err(format!(
                "{shown}: refusing the FMU archive: entry \"{}\" {why}, so it could be extracted outside the FMU folder",
                name.escape_debug()
            ));
        }
    }
    let mut xml = String::new();
    zip.by_name("modelDescription.xml")
        .map_err(|e| {
            format!("{shown}: refusing the FMU archive: no modelDescription.xml at its root ({e})")
        })?
        .read_to_string(&mut xml)
        .map_err(|e| format!("{shown}: modelDescription.xml cannot be read as UTF-8 text: {e}"))?;
    roxmltree::Document::parse(&xml).map_err(|e| {
        // roxmltree places "the document ends too early" errors at 1:1; the place is the end.
        let (row, col) = match e {
            roxmltree::Error::UnclosedRootNode | roxmltree::Error::UnexpectedEndOfStream => {
                let last = xml.trim_end().lines().last().unwrap_or("");
                (
                    xml.trim_end().lines().count().max(1),
                    last.chars().count() + 1,
                )
            }
            _ => (e.pos().row as usize, e.pos().col as usize),
        };
        format!("{shown}: modelDescription.xml does not parse: line {row}, column {col}: {e}")
    })?;
    Ok(())
}

/// The zip archive `zip` with the entries `(name, content)` added (or replacing those of the same
/// name), the others copied as they are.
pub fn with_entries<N: AsRef<str>, C: AsRef<[u8]>>(
    zip: &[u8],
    entries: &[(N, C)],
) -> Result<Vec<u8>, String> {
    use std::io::Write;
    let err = |e: &dyn std::fmt::Display| format!("rewriting the archive: {e}");
    let mut src = zip::ZipArchive::new(std::io::Cursor::new(zip)).map_err(|e| err(&e))?;
    let mut out = zip::ZipWriter::new(std::io::Cursor::new(Vec::new()));
    for i in 0..src.len() {
        let f = src.by_index_raw(i).map_err(|e| err(&e))?;
        if !entries.iter().any(|(n, _)| n.as_ref() == f.name()) {
            out.raw_copy_file(f).map_err(|e| err(&e))?;
        }
    }
    let o = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .unix_permissions(0o644);
    for (name, content) in entries {
        out.start_file(name.as_ref(), o).map_err(|e| err(&e))?;
        out.write_all(content.as_ref()).map_err(|e| err(&e))?;
    }
    Ok(out.finish().map_err(|e| err(&e))?.into_inner())
}

#[cfg(test)]
mod tests {
    use super::unsafe_name;

    #[test]
    fn names() {
        for ok in [
            "modelDescription.xml",
            "binaries/linux64/x.so",
            "resources/a..b.toml",
            "documentation/",
        ] {
            assert_eq!(unsafe_name(ok), None, "{ok}");
        }
        for bad in [
            "../evil.txt",
            "/abs.txt",
            "a\\b.txt",
            "resources/../../x",
            "C:/x",
            "a/..",
            "..",
        ] {
            assert!(unsafe_name(bad).is_some(), "{bad}");
        }
    }
}
