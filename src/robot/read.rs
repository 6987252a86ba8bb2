//! Reading the files a user names (robot files, homework sheets): regular files of at most
//! [`MAX_FILE_BYTES`], UTF-8 text. A device (`/dev/zero`), a FIFO or a folder is refused before
//! it is opened, so nothing blocks and nothing reads without end.

use super::RobotError;
use crate::i18n::FileMsg;
use std::io::Read;
use std::path::Path;

/// The most a robot file or a sheet may hold: 1 MiB (the largest bundled robot is 6 KiB).
pub const MAX_FILE_BYTES: u64 = 1 << 20;

/// The text of the regular file at `path`.
///
/// # Errors
/// An error naming the file (no place, no key): missing, not a regular file, larger than
/// [`MAX_FILE_BYTES`], unreadable or not UTF-8 (never any of its content).
pub fn read_text(path: &Path) -> Result<String, RobotError> {
    let name = path.display().to_string();
    let name = name.as_str();
    let refused = |message: &FileMsg<'_>| RobotError::whole("", message);
    let unreadable = |e: std::io::Error| refused(&FileMsg::CannotRead { name, why: &e.to_string() });
    let metadata = std::fs::metadata(path).map_err(unreadable)?;
    if !metadata.is_file() {
        return Err(refused(&FileMsg::NotRegular { name }));
    }
    let too_large = || refused(&FileMsg::TooLarge { name, kib: MAX_FILE_BYTES >> 10 });
    if metadata.len() > MAX_FILE_BYTES {
        return Err(too_large());
    }
    let file = std::fs::File::open(path).map_err(unreadable)?;
    // A file that grows while it is read (or reports no size, as in /proc) is cut off too.
    let mut bytes = Vec::new();
    file.take(MAX_FILE_BYTES + 1).read_to_end(&mut bytes).map_err(unreadable)?;
    if bytes.len() as u64 > MAX_FILE_BYTES {
        return Err(too_large());
    }
    String::from_utf8(bytes).map_err(|e| refused(&FileMsg::NotUtf8 { name, at: e.utf8_error().valid_up_to() }))
}
