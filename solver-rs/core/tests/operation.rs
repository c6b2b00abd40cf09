//! The recorded operation's codec: the share link's binary log format,
//! round trips, and a decoder that is total on arbitrary bytes.

use proptest::prelude::*;
use tsuru_core::operation::{
    decode_log, encode_log, js_round, read_log, to_grid, validate_log, DecodeError, Operation, GRID, MAX_OPERATIONS,
};

const HALF: i64 = 1 << 19;
const ONE: i64 = 1 << 20;

#[test]
fn a_crease_is_written_as_the_share_link_writes_it() {
    let op = Operation::Crease { segments: vec![[HALF, 0, HALF, ONE]] };
    // count 1, tag 0, one segment, then zigzag varints: 2¹⁹ → 2²⁰, 0, 2¹⁹, 2²⁰ → 2²¹.
    let bytes = [1, 0, 1, 0x80, 0x80, 0x40, 0, 0x80, 0x80, 0x40, 0x80, 0x80, 0x80, 0x01];
    assert_eq!(encode_log(std::slice::from_ref(&op)), bytes);
    assert_eq!(decode_log(&bytes), Ok(vec![op]));
}

#[test]
fn a_fold_writes_a_negative_angle_as_zigzag() {
    let op = Operation::Fold { face: [0, 0], axis: [0, 0], angle: -18000 };
    // 35999 = 0x8C9F: LEB128 0x9F 0x99 0x02.
    assert_eq!(encode_log(&[op]), [1, 1, 0, 0, 0, 0, 0x9F, 0x99, 0x02]);
}

#[test]
fn the_grid_rounds_halves_up_as_javascript_does() {
    assert_eq!(js_round(-2.5), -2.0);
    assert_eq!(js_round(2.5), 3.0);
    assert_eq!(js_round(0.49999999999999994), 0.0);
    assert_eq!(to_grid(0.5), HALF);
    assert_eq!(to_grid(-0.5 / GRID), 0);
}

#[test]
fn damaged_and_hostile_bytes_are_refused_by_kind() {
    assert_eq!(read_log(&[]), Err(DecodeError::Corrupt("truncated")));
    assert_eq!(read_log(&[0, 0]), Err(DecodeError::Corrupt("trailing bytes")));
    assert_eq!(read_log(&[1, 10]), Err(DecodeError::Invalid("unknown operation 10".into())));
    assert_eq!(read_log(&[1, 9, 9, 0, 0, 0, 0]), Err(DecodeError::Invalid("a compound fold of unknown kind 9".into())));
    assert_eq!(read_log(&[0xff; 9]), Err(DecodeError::Corrupt("number too long")));
    // More operations than a log holds, however many bytes follow.
    let mut many = Vec::new();
    let mut n = MAX_OPERATIONS as u64 + 1;
    while n >= 0x80 {
        many.push((n % 0x80) as u8 | 0x80);
        n /= 0x80;
    }
    many.push(n as u8);
    assert_eq!(read_log(&many), Err(DecodeError::TooLarge));
    // A count the remaining bytes cannot hold.
    assert_eq!(read_log(&[1, 0, 100, 0]), Err(DecodeError::Corrupt("truncated")));
}

#[test]
fn the_bounds_are_the_share_links() {
    let ok = |op: Operation| validate_log(&[op]).is_ok();
    assert!(ok(Operation::Fold { face: [0, ONE], axis: [HALF, HALF], angle: 18000 }));
    assert!(!ok(Operation::Fold { face: [0, ONE + 1], axis: [HALF, HALF], angle: 0 }));
    assert!(!ok(Operation::Fold { face: [0, 0], axis: [0, 0], angle: 18001 }));
    assert!(!ok(Operation::Crease { segments: vec![] }));
    assert!(!ok(Operation::Squash { direction: [0, 0, 0], point: [0, 0, 0], factor: 0 }));
    assert!(!ok(Operation::Squash { direction: [0, 0, -ONE], point: [0, 0, 0], factor: 1001 }));
    assert!(ok(Operation::Squash { direction: [0, 0, -ONE], point: [0, 0, -1000 * ONE], factor: 1000 }));
    let pattern = Operation::CreasePattern { segments: vec![[0, 0, ONE, ONE]] };
    assert!(validate_log(std::slice::from_ref(&pattern)).is_ok());
    assert!(validate_log(&[Operation::Crease { segments: vec![[0, 0, ONE, ONE]] }, pattern]).is_err());
}

fn unit() -> impl Strategy<Value = i64> {
    0..=ONE
}

fn segment() -> impl Strategy<Value = [i64; 4]> {
    [unit(), unit(), unit(), unit()]
}

fn operation() -> impl Strategy<Value = Operation> {
    let angle = -18000i64..=18000;
    let far = -1000 * ONE..=1000 * ONE;
    prop_oneof![
        prop::collection::vec(segment(), 1..6).prop_map(|segments| Operation::Crease { segments }),
        ([unit(), unit()], [unit(), unit()], angle.clone()).prop_map(|(face, axis, angle)| Operation::Fold { face, axis, angle }),
        ([far.clone(), far.clone(), ONE..=2 * ONE], [far.clone(), far.clone(), far], 0i64..=1000)
            .prop_map(|(direction, point, factor)| Operation::Squash { direction, point, factor }),
        ([unit(), unit()], prop::collection::vec((segment(), angle), 1..6)).prop_map(|(face, pairs)| {
            let (segments, angles) = pairs.into_iter().unzip();
            Operation::Collapse { face, segments, angles }
        }),
    ]
}

proptest! {
    #[test]
    fn every_log_round_trips(ops in prop::collection::vec(operation(), 0..8)) {
        let bytes = encode_log(&ops);
        prop_assert_eq!(decode_log(&bytes), Ok(ops));
    }

    #[test]
    fn any_bytes_give_a_log_or_an_error(bytes in prop::collection::vec(any::<u8>(), 0..64)) {
        // Total: never a panic; a log that reads is written back as the same bytes.
        if let Ok(ops) = read_log(&bytes) {
            let again = encode_log(&ops);
            prop_assert_eq!(read_log(&again), Ok(ops));
        }
        let _ = decode_log(&bytes);
    }

    #[test]
    fn a_valid_log_cut_short_is_refused(ops in prop::collection::vec(operation(), 1..4), cut in 1usize..8) {
        let bytes = encode_log(&ops);
        let cut = cut.min(bytes.len());
        prop_assert!(decode_log(&bytes[..bytes.len() - cut]).is_err());
    }
}
