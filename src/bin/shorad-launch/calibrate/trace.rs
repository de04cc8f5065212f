//! A measured trace: a CSV file with a `time` column [s] and a column named after the signal;
//! every value a finite number, the times strictly increasing. Anything else is refused with
//! the line and the reason.

use std::path::Path;

/// The samples of one signal.
#[derive(Clone, Debug, PartialEq)]
pub struct Trace {
    pub time: Vec<f64>,
    pub value: Vec<f64>,
}

/// Splits one CSV line into fields (double quotes around a field are removed).
fn fields(line: &str) -> Vec<&str> {
    line.split(',')
        .map(|f| f.trim().trim_matches('"').trim())
        .collect()
}

/// Reads `signal` against `time` from the CSV file at `path`.
pub fn read(path: &Path, signal: &str) -> Result<Trace, String> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| format!("cannot read the trace {}: {e}", path.display()))?;
    let what = path.display();
    let mut lines = text
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty());
    let (_, header) = lines
        .next()
        .ok_or_else(|| format!("{what}: empty file, expected a header with time and {signal}"))?;
    let names = fields(header);
    let column = |n: &str| names.iter().position(|h| *h == n);
    let t_col = column("time").ok_or_else(|| {
        format!(
            "{what}: no column \"time\" (the header has: {})",
            names.join(", ")
        )
    })?;
    let s_col = column(signal).ok_or_else(|| {
        format!(
            "{what}: no column \"{signal}\" for --signal (the header has: {})",
            names.join(", ")
        )
    })?;
    let mut trace = Trace {
        time: Vec::new(),
        value: Vec::new(),
    };
    for (i, line) in lines {
        let f = fields(line);
        let number = |col: usize, name: &str| -> Result<f64, String> {
            let raw = f.get(col).copied().unwrap_or("");
            let v: f64 = raw
                .parse()
                .map_err(|_| format!("{what}, line {}: {name} {raw:?} is not a number", i + 1))?;
            if !v.is_finite() {
                return Err(format!(
                    "{what}, line {}: {name} is {v}, not a finite number",
                    i + 1
                ));
            }
            Ok(v)
        };
        let t = number(t_col, "time")?;
        let v = number(s_col, signal)?;
        if let Some(&prev) = trace.time.last() {
            if t == prev {
                return Err(format!("{what}, line {}: time {t} s appears twice", i + 1));
            }
            if t < prev {
                return Err(format!(
                    "{what}, line {}: time {t} s comes after {prev} s: the times must increase",
                    i + 1
                ));
            }
        }
        if t < 0.0 {
            return Err(format!(
                "{what}, line {}: time {t} s is before the launch starts (0 s)",
                i + 1
            ));
        }
        trace.time.push(t);
        trace.value.push(v);
    }
    Ok(trace)
}

impl Trace {
    /// The samples with t0 ≤ t ≤ t1.
    pub fn window(&self, (t0, t1): (f64, f64)) -> Trace {
        let keep: Vec<usize> = (0..self.time.len())
            .filter(|&k| self.time[k] >= t0 && self.time[k] <= t1)
            .collect();
        Trace {
            time: keep.iter().map(|&k| self.time[k]).collect(),
            value: keep.iter().map(|&k| self.value[k]).collect(),
        }
    }

    /// Whether the trace can determine `fitted` parameters of a launcher whose slowest and
    /// fastest modes are `slow` and `fast` [Hz]: enough samples, at least two periods of the
    /// slowest mode, at least ten samples per period of the fastest.
    pub fn check_length(&self, fitted: usize, slow: f64, fast: f64) -> Result<(), String> {
        let n = self.time.len();
        let need = (10 * fitted).max(50);
        if n < need {
            return Err(format!(
                "the trace has {n} samples in the window: fitting {fitted} parameters needs at least {need}"
            ));
        }
        let span = self.time[n - 1] - self.time[0];
        if span < 2.0 / slow {
            return Err(format!(
                "the trace spans {span:.3} s in the window: too short for the launcher's slowest mode ({slow:.2} Hz), which needs at least two periods ({:.3} s)",
                2.0 / slow
            ));
        }
        let gap = self
            .time
            .windows(2)
            .map(|w| w[1] - w[0])
            .fold(0.0, f64::max);
        if gap > 0.1 / fast {
            return Err(format!(
                "the trace has a gap of {gap:.4} s: the launcher's fastest mode ({fast:.2} Hz) needs a sample at least every {:.4} s",
                0.1 / fast
            ));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn trace_of(text: &str) -> Result<Trace, String> {
        let dir = std::env::temp_dir().join(format!("trace-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join(format!("{}.csv", text.len()));
        std::fs::write(&path, text).unwrap();
        let r = read(&path, "stand.a");
        let _ = std::fs::remove_file(&path);
        r
    }

    #[test]
    fn good_and_bad_traces() {
        let t = trace_of("\"time\",x,\"stand.a\"\n0,1,2\n0.001,1,3\n").unwrap();
        assert_eq!(t.time, vec![0.0, 0.001]);
        assert_eq!(t.value, vec![2.0, 3.0]);
        for (text, why) in [
            ("time,x\n0,1\n", "no column \"stand.a\""),
            ("t,stand.a\n0,1\n", "no column \"time\""),
            ("time,stand.a\n0,1\n0,2\n", "appears twice"),
            ("time,stand.a\n0.1,1\n0.05,2\n", "must increase"),
            ("time,stand.a\n0,1\n0.1,NaN\n", "not a finite number"),
            ("time,stand.a\n0,1\n0.1,x\n", "is not a number"),
            ("", "empty file"),
        ] {
            let e = trace_of(text).unwrap_err();
            assert!(e.contains(why), "{text:?}: {e}");
        }
    }

    #[test]
    fn length_checks() {
        let t = Trace {
            time: (0..3000).map(|k| k as f64 * 1e-3).collect(),
            value: vec![0.0; 3000],
        };
        assert!(t.check_length(4, 1.49, 4.5).is_ok());
        assert!(t
            .window((0.0, 1.0))
            .check_length(4, 1.49, 4.5)
            .unwrap_err()
            .contains("too short"));
        let sparse = Trace {
            time: (0..60).map(|k| k as f64 * 0.05).collect(),
            value: vec![0.0; 60],
        };
        assert!(sparse
            .check_length(4, 1.49, 4.5)
            .unwrap_err()
            .contains("gap"));
    }
}
