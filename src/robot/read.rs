//! Reading the files a user names (robot files, homework sheets): regular files of at most
//! [`MAX_FILE_BYTES`], UTF-8 text. A device (`/dev/zero`), a FIFO or a folder is refused before
//! it is opened, so nothing blocks and nothing reads without end.

use std::io::Read;
use std::path::Path;

/// The most a robot file or a sheet may hold: 1 MiB (the largest bundled robot is 6 KiB).
pub const MAX_FILE_BYTES: u64 = 1 << 20;

/// The text of the regular file at `path`.
///
/// # Errors
/// A message naming the file: missing, not a regular file, larger than [`MAX_FILE_BYTES`],
/// unreadable or not UTF-8 (never any of its content).
pub fn read_text(path: &Path) -> Result<String, String> {
    let name = path.display();
    let metadata = std::fs::metadata(path).map_err(|e| format!("cannot read {name}: {e}"))?;
    if !metadata.is_file() {
        return Err(format!("{name} is not a regular file (a folder, a device or a pipe): give a .toml file"));
    }
    let too_large = || format!("{name} is larger than {} KiB: not a robot file or a sheet", MAX_FILE_BYTES >> 10);
    if metadata.len() > MAX_FILE_BYTES {
        return Err(too_large());
    }
    let file = std::fs::File::open(path).map_err(|e| format!("cannot read {name}: {e}"))?;
    // A file that grows while it is read (or reports no size, as in /proc) is cut off too.
    let mut bytes = Vec::new();
    file.take(MAX_FILE_BYTES + 1).read_to_end(&mut bytes).map_err(|e| format!("cannot read {name}: {e}"))?;
    if bytes.len() as u64 > MAX_FILE_BYTES {
        return Err(too_large());
    }
    String::from_utf8(bytes).map_err(|e| {
        format!("{name} is not UTF-8 text (byte {} is not): not a robot file or a sheet", e.utf8_error().valid_up_to())
    })
}
