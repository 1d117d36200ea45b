//! The process-wide, thread-safe, hash-consed store of expression nodes.
//!
//! Invariant: a node is stored exactly once, so two structurally equal nodes
//! have the same index and expression equality is index equality. Nodes are
//! never removed or changed once stored (the arena lives as long as the
//! process, like a string interner), which is what lets readers get a
//! `&'static Node` without taking any lock.
//!
//! Layout: node slots live in chunks whose sizes double (1024, 2048, …), each
//! chunk allocated once and published through a `OnceLock`, so reading a node
//! is two atomic acquire loads and an index computation — no `unsafe`. New
//! nodes are interned through sixteen mutex-protected hash tables (shards
//! chosen by a fixed hash of the node), so two threads building different
//! nodes rarely wait for each other; each table keeps 32 bits of every stored
//! node's hash, so it grows without hashing nodes again ([`NodeTable`]).
//! Hashes only choose a shard and a slot; they never influence any order the
//! user can see.
//!
//! Every construction hashes its node here, so the hash is a cheap fixed
//! multiply-rotate hash ([`NodeHasher`]) rather than the standard library's
//! SipHash, which took about half of the time of building a sum of 1000
//! products (measured with callgrind, `crates/cas/benches/core.rs`).

use std::hash::{BuildHasher, BuildHasherDefault, Hasher};
use std::sync::atomic::{AtomicU32, Ordering};
use std::sync::{Mutex, OnceLock};

use crate::expr::Node;

/// log2 of the size of the first chunk.
const FIRST_CHUNK_BITS: u32 = 10;
/// Number of chunks; together they hold just under 2^32 nodes.
const N_CHUNKS: usize = 22;
/// Number of interning shards (a power of two: a shard is chosen by the top
/// bits of the hash).
const N_SHARDS: usize = 16;

/// The FxHash function of rustc (the `rustc-hash` crate): each word is mixed
/// in with a rotate, an xor and a multiplication by a fixed odd constant. It is
/// fast on the short sequences of small integers a node hashes to, and fixed,
/// so the arena behaves the same in every run.
#[derive(Default, Clone, Copy)]
struct NodeHasher {
    hash: u64,
}

impl NodeHasher {
    const MULTIPLIER: u64 = 0x517c_c1b7_2722_0a95;

    fn add_word(&mut self, word: u64) {
        self.hash = (self.hash.rotate_left(5) ^ word).wrapping_mul(Self::MULTIPLIER);
    }
}

impl Hasher for NodeHasher {
    fn write(&mut self, bytes: &[u8]) {
        for chunk in bytes.chunks(8) {
            let mut word = [0u8; 8];
            word[..chunk.len()].copy_from_slice(chunk);
            self.add_word(u64::from_le_bytes(word));
        }
    }

    fn write_u8(&mut self, value: u8) {
        self.add_word(u64::from(value));
    }

    fn write_u16(&mut self, value: u16) {
        self.add_word(u64::from(value));
    }

    fn write_u32(&mut self, value: u32) {
        self.add_word(u64::from(value));
    }

    fn write_u64(&mut self, value: u64) {
        self.add_word(value);
    }

    fn write_usize(&mut self, value: usize) {
        self.add_word(value as u64);
    }

    fn finish(&self) -> u64 {
        self.hash
    }
}

/// A shard's table: open addressing with linear probing over slots that
/// hold a stored node's index and the top 32 bits of its hash.
///
/// Keeping the hash beside the index means that growing the table never
/// hashes a node again (a `HashMap` keyed by the node rehashed every stored
/// node at each doubling, 8 % of building new expressions), and a probe
/// compares nodes only when the 32-bit tags agree.
struct NodeTable {
    slots: Vec<TableSlot>,
    len: usize,
}

#[derive(Clone, Copy)]
struct TableSlot {
    tag: u32,
    index: u32,
}

impl TableSlot {
    const EMPTY: TableSlot = TableSlot {
        tag: 0,
        index: u32::MAX,
    };
}

impl NodeTable {
    const INITIAL_SLOTS: usize = 64;

    fn new() -> NodeTable {
        NodeTable {
            slots: Vec::new(),
            len: 0,
        }
    }

    /// The index of the stored node equal to `node`, or the slot where it
    /// would be inserted.
    fn find(&self, tag: u32, node: &Node) -> Result<u32, usize> {
        let mask = self.slots.len() - 1;
        let mut position = tag as usize & mask;
        loop {
            let slot = self.slots[position];
            if slot.index == u32::MAX {
                return Err(position);
            }
            if slot.tag == tag && self::node(slot.index) == node {
                return Ok(slot.index);
            }
            position = (position + 1) & mask;
        }
    }

    /// Makes room for one more entry (load factor at most 1/2).
    fn reserve_one(&mut self) {
        if (self.len + 1) * 2 <= self.slots.len() {
            return;
        }
        let new_size = (self.slots.len() * 2).max(Self::INITIAL_SLOTS);
        let old = std::mem::replace(&mut self.slots, vec![TableSlot::EMPTY; new_size]);
        let mask = new_size - 1;
        for slot in old.into_iter().filter(|slot| slot.index != u32::MAX) {
            let mut position = slot.tag as usize & mask;
            while self.slots[position].index != u32::MAX {
                position = (position + 1) & mask;
            }
            self.slots[position] = slot;
        }
    }
}

struct Arena {
    chunks: [OnceLock<Box<[OnceLock<Node>]>>; N_CHUNKS],
    shards: [Mutex<NodeTable>; N_SHARDS],
    next_index: AtomicU32,
}

fn arena() -> &'static Arena {
    static ARENA: OnceLock<Arena> = OnceLock::new();
    ARENA.get_or_init(|| Arena {
        chunks: std::array::from_fn(|_| OnceLock::new()),
        shards: std::array::from_fn(|_| Mutex::new(NodeTable::new())),
        next_index: AtomicU32::new(0),
    })
}

/// The chunk number and the offset inside it of node `index`.
fn location(index: u32) -> (usize, usize) {
    let shifted = u64::from(index) + (1u64 << FIRST_CHUNK_BITS);
    let top_bit = 63 - shifted.leading_zeros();
    let chunk = (top_bit - FIRST_CHUNK_BITS) as usize;
    let offset = (shifted - (1u64 << top_bit)) as usize;
    (chunk, offset)
}

fn chunk(chunk_number: usize) -> &'static [OnceLock<Node>] {
    arena().chunks[chunk_number].get_or_init(|| {
        let size = 1usize << (FIRST_CHUNK_BITS as usize + chunk_number);
        (0..size).map(|_| OnceLock::new()).collect()
    })
}

/// Returns the index of `node`, storing it first if it is new.
pub(crate) fn intern(node: Node) -> u32 {
    // The top bits: the multiplication leaves the low bits of an FxHash weak.
    let hash = BuildHasherDefault::<NodeHasher>::default().hash_one(&node);
    let shard_number = (hash >> (64 - N_SHARDS.trailing_zeros())) as usize;
    // The tag skips the shard bits, which are equal within a shard.
    let tag = (hash >> (32 - N_SHARDS.trailing_zeros())) as u32;
    let mut shard = arena().shards[shard_number]
        .lock()
        .unwrap_or_else(|poisoned| poisoned.into_inner());
    shard.reserve_one();
    let position = match shard.find(tag, &node) {
        Ok(index) => return index,
        Err(position) => position,
    };
    let index = arena().next_index.fetch_add(1, Ordering::Relaxed);
    // The arena holds about four billion nodes; running out is a resource
    // exhaustion like running out of memory, not a user error.
    assert!(index < u32::MAX - 2048, "expression arena exhausted");
    let (chunk_number, offset) = location(index);
    // The slot is fresh (indices are handed out once), so this stores `node`.
    chunk(chunk_number)[offset].get_or_init(|| node);
    shard.slots[position] = TableSlot { tag, index };
    shard.len += 1;
    index
}

/// The node stored at `index`. Only indices returned by [`intern`] exist, and
/// their slot is filled before the index is returned.
pub(crate) fn node(index: u32) -> &'static Node {
    let (chunk_number, offset) = location(index);
    match arena().chunks[chunk_number]
        .get()
        .and_then(|slots| slots[offset].get())
    {
        Some(node) => node,
        None => unreachable!("expression index {index} was not produced by the arena"),
    }
}

#[cfg(test)]
mod tests {
    use super::location;

    #[test]
    fn locations_cover_chunks_without_gaps() {
        assert_eq!(location(0), (0, 0));
        assert_eq!(location(1023), (0, 1023));
        assert_eq!(location(1024), (1, 0));
        assert_eq!(location(1024 + 2047), (1, 2047));
        assert_eq!(location(1024 + 2048), (2, 0));
    }

    /// Interning survives many table doublings: re-interning returns the
    /// first index, and distinct nodes get distinct indices.
    #[test]
    fn interning_is_stable_across_table_growth() {
        use crate::expr::Node;
        use crate::number::Number;
        let value = |i: i64| Node::Number(Number::integer(3_000_000_007 + 7 * i));
        let first: Vec<u32> = (0..20_000).map(|i| super::intern(value(i))).collect();
        let again: Vec<u32> = (0..20_000).map(|i| super::intern(value(i))).collect();
        assert_eq!(first, again);
        let mut sorted = first.clone();
        sorted.sort_unstable();
        sorted.dedup();
        assert_eq!(sorted.len(), first.len());
        assert!(
            first
                .iter()
                .zip(0..)
                .all(|(&index, i)| *super::node(index) == value(i))
        );
    }

    /// Small integers come from the cache and equal the interned node.
    #[test]
    fn small_integer_cache_agrees_with_interning() {
        use crate::expr::{Expr, Node};
        use crate::number::Number;
        for value in [-1025, -1024, -1, 0, 1, 7, 1024, 1025, i64::MAX, i64::MIN] {
            let cached = Expr::integer(value);
            let interned = Expr::intern(Node::Number(Number::integer(value)));
            assert_eq!(cached, interned, "{value}");
            assert_eq!(cached.as_i64(), Some(value));
            assert_eq!(Expr::number(Number::integer(value)), interned);
        }
    }

    /// Every stored node takes a slot of this size, and a process builds
    /// millions. Fresh slots cost page faults: with symbols stored inline
    /// (176-byte slots), building new expressions took a third longer.
    #[test]
    fn node_slots_stay_small() {
        let slot = std::mem::size_of::<std::sync::OnceLock<crate::expr::Node>>();
        assert!(slot <= 104, "a node slot takes {slot} bytes");
    }
}
