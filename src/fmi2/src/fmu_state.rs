//! Serialised FMU states: a versioned blob with a header checked on load,
//! so a blob from another FMU, another version or a corrupted copy is
//! refused with a message instead of being misread.
//!
//! Layout (little endian):
//! `magic "SFTFMUST" | format u32 | model state version u32 | guid length u32 |
//! guid bytes | payload length u64 | FNV-1a 64 checksum of payload u64 | payload`
//! where the payload is the bincode encoding of the instance snapshot.

use bincode::Options;

use crate::instance::Snapshot;
use crate::model::Model;

const MAGIC: &[u8; 8] = b"SFTFMUST";
const FORMAT: u32 = 1;

fn fnv1a64(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in bytes {
        h ^= *b as u64;
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

fn codec(limit: u64) -> impl Options {
    // The limit keeps a hostile length prefix from allocating without bound.
    bincode::DefaultOptions::new()
        .with_fixint_encoding()
        .with_little_endian()
        .with_limit(limit)
}

pub fn serialize<M: Model>(s: &Snapshot<M>) -> Result<Vec<u8>, String> {
    let payload = codec(u64::MAX)
        .serialize(s)
        .map_err(|e| format!("the FMU state could not be serialised: {e}"))?;
    Ok(seal::<M>(&payload))
}

/// The blob of a payload: the header of this FMU and this build, the length
/// and the checksum put in front of it.
pub fn seal<M: Model>(payload: &[u8]) -> Vec<u8> {
    let guid = M::table().guid.as_bytes();
    let mut out = Vec::with_capacity(40 + guid.len() + payload.len());
    out.extend_from_slice(MAGIC);
    out.extend_from_slice(&FORMAT.to_le_bytes());
    out.extend_from_slice(&M::STATE_VERSION.to_le_bytes());
    out.extend_from_slice(&(guid.len() as u32).to_le_bytes());
    out.extend_from_slice(guid);
    out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    out.extend_from_slice(&fnv1a64(payload).to_le_bytes());
    out.extend_from_slice(payload);
    out
}

struct Reader<'a> {
    bytes: &'a [u8],
    at: usize,
}

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize, what: &str) -> Result<&'a [u8], String> {
        if self.bytes.len() - self.at < n {
            return Err(format!(
                "the serialised FMU state is truncated ({} bytes; ended while reading the {what})",
                self.bytes.len()
            ));
        }
        let s = &self.bytes[self.at..self.at + n];
        self.at += n;
        Ok(s)
    }
    fn u32(&mut self, what: &str) -> Result<u32, String> {
        Ok(u32::from_le_bytes(self.take(4, what)?.try_into().unwrap()))
    }
    fn u64(&mut self, what: &str) -> Result<u64, String> {
        Ok(u64::from_le_bytes(self.take(8, what)?.try_into().unwrap()))
    }
}

/// The payload of a blob, once its header says it is a state of this FMU
/// and this build, complete and intact.
pub fn open<M: Model>(bytes: &[u8]) -> Result<&[u8], String> {
    let table = M::table();
    let mut r = Reader { bytes, at: 0 };
    if r.take(8, "header")? != MAGIC {
        return Err("the bytes are not a serialised FMU state of this project (bad magic)".into());
    }
    let format = r.u32("format version")?;
    if format != FORMAT {
        return Err(format!("serialisation format {format} is not supported (this FMU writes {FORMAT})"));
    }
    let version = r.u32("model state version")?;
    let guid_len = r.u32("GUID length")? as usize;
    let guid = r.take(guid_len, "GUID")?;
    if guid != table.guid.as_bytes() {
        return Err(format!(
            "the FMU state belongs to another FMU (GUID {}); this is {} with GUID {}",
            String::from_utf8_lossy(guid),
            table.model_identifier,
            table.guid
        ));
    }
    if version != M::STATE_VERSION {
        return Err(format!(
            "the FMU state was written by state version {version} of {}; this build reads version {}",
            table.model_identifier,
            M::STATE_VERSION
        ));
    }
    let len = r.u64("payload length")?;
    let checksum = r.u64("checksum")?;
    let payload = r.take(usize::try_from(len).map_err(|_| "payload length overflows")?, "payload")?;
    if r.at != bytes.len() {
        return Err(format!("{} unexpected bytes after the FMU state", bytes.len() - r.at));
    }
    if fnv1a64(payload) != checksum {
        return Err("the FMU state is corrupted (checksum mismatch)".into());
    }
    Ok(payload)
}

/// The snapshot a blob holds. Its header and checksum are checked here; what
/// it holds is checked by [`crate::instance::Instance::check_restored`].
pub fn deserialize<M: Model>(bytes: &[u8]) -> Result<Snapshot<M>, String> {
    let payload = open::<M>(bytes)?;
    codec(payload.len() as u64)
        .deserialize(payload)
        .map_err(|e| format!("the FMU state could not be read: {e}"))
}
