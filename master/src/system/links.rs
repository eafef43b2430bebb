//! The connections resolved to typed slots of the components' stores, and the algebraic loops among them (from the
//! declared output dependencies, `<ModelStructure><Outputs>`).

use super::store::Kind;
use crate::description::VariableInfo;

/// One connection, resolved: from output slot `from` of component `source` to input slot `to` of component `target`.
#[derive(Debug, Clone)]
pub(super) struct Link {
    pub(super) source: usize,
    pub(super) from: (Kind, usize),
    pub(super) target: usize,
    pub(super) to: (Kind, usize),
    pub(super) factor: f64,
    pub(super) offset: f64,
    /// The connected output (of `source`) and input (of `target`), for the dependency graph.
    pub(super) output: VariableInfo,
    pub(super) input: VariableInfo,
}

/// Whether link `b` continues link `a` algebraically: `a` feeds the component `b` leaves from, and `b`'s output
/// depends directly on `a`'s input (as declared in `<Outputs>`, or — undeclared — on every input).
pub(super) fn feeds_through(a: &Link, b: &Link) -> bool {
    a.target == b.source && b.output.depends_on(a.input.value_reference)
}

/// The algebraic loops among `links`: cycles of connections in which each output depends directly on the input the
/// previous connection sets, so that no component's outputs are known before the others'. Each loop once, as its
/// chain of connections (`a.y → b.u, b.y → a.u`), component names from `names`.
pub(super) fn algebraic_loops(links: &[Link], names: &[String]) -> Vec<String> {
    let n = links.len();
    let next: Vec<Vec<usize>> =
        (0..n).map(|a| (0..n).filter(|&b| feeds_through(&links[a], &links[b])).collect()).collect();
    let mut seen: Vec<Vec<usize>> = Vec::new();
    let mut loops = Vec::new();
    for start in 0..n {
        // Breadth-first from `start` to itself: the shortest cycle through it.
        let mut parent = vec![usize::MAX; n];
        let mut queue = std::collections::VecDeque::from([start]);
        let mut closed = None;
        while let Some(a) = queue.pop_front() {
            for &b in &next[a] {
                if b == start {
                    closed = Some(a);
                    break;
                }
                if parent[b] == usize::MAX {
                    parent[b] = a;
                    queue.push_back(b);
                }
            }
            if closed.is_some() {
                break;
            }
        }
        let Some(mut last) = closed else { continue };
        let mut cycle = vec![last];
        while last != start {
            last = parent[last];
            cycle.push(last);
        }
        cycle.reverse();
        let mut key = cycle.clone();
        key.sort_unstable();
        if seen.contains(&key) {
            continue;
        }
        seen.push(key);
        let chain: Vec<String> = cycle
            .iter()
            .map(|&l| {
                let l = &links[l];
                format!("{}.{} → {}.{}", names[l.source], l.output.name, names[l.target], l.input.name)
            })
            .collect();
        loops.push(chain.join(", "));
    }
    loops
}
