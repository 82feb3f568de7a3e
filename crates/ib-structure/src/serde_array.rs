//! Serde for `[f64; D]` with a const-generic `D` (serde's own impls cover concrete lengths
//! only). Same representation as serde's arrays: a tuple of `D` numbers.

use std::fmt;
use std::marker::PhantomData;

use serde::de::{Error, SeqAccess, Visitor};
use serde::ser::SerializeTuple;
use serde::{Deserializer, Serializer};

pub(crate) fn serialize<S: Serializer, const D: usize>(
    a: &[f64; D],
    s: S,
) -> Result<S::Ok, S::Error> {
    let mut t = s.serialize_tuple(D)?;
    for v in a {
        t.serialize_element(v)?;
    }
    t.end()
}

struct ArrayVisitor<const D: usize>(PhantomData<[f64; D]>);

impl<'de, const D: usize> Visitor<'de> for ArrayVisitor<D> {
    type Value = [f64; D];

    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        write!(f, "an array of {D} numbers")
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<[f64; D], A::Error> {
        let mut out = [0.0; D];
        for (i, slot) in out.iter_mut().enumerate() {
            *slot = seq
                .next_element()?
                .ok_or_else(|| A::Error::invalid_length(i, &self))?;
        }
        if seq.next_element::<f64>()?.is_some() {
            return Err(A::Error::invalid_length(D + 1, &self));
        }
        Ok(out)
    }
}

pub(crate) fn deserialize<'de, De: Deserializer<'de>, const D: usize>(
    d: De,
) -> Result<[f64; D], De::Error> {
    d.deserialize_tuple(D, ArrayVisitor::<D>(PhantomData))
}
