//! CL data (CSV) of a tool path (`cam.md`): a header, then per pose its index, the arc length
//! `s` of the tip path, the tip, the unit axis, the contact point and the fixed normal there.

use super::{num, ToolPath, DIRECTION_DECIMALS, LENGTH_DECIMALS};
use std::io::{self, Write};

/// The header line of the CL data.
pub const CL_HEADER: &str = "index,s,x,y,z,i,j,k,cc_x,cc_y,cc_z,nx,ny,nz";

/// Writes `path` as CL data to `w`.
pub fn write_cl(w: &mut dyn Write, path: &ToolPath) -> io::Result<()> {
    let len = |x: f64| num(x, LENGTH_DECIMALS);
    let dir = |x: f64| num(x, DIRECTION_DECIMALS);
    writeln!(w, "{CL_HEADER}")?;
    let mut s = 0.0;
    for (i, p) in path.points.iter().enumerate() {
        if i > 0 {
            s += (p.tip - path.points[i - 1].tip).norm();
        }
        let a = p.axis.normalize();
        writeln!(
            w,
            "{i},{},{},{},{},{},{},{},{},{},{},{},{},{}",
            len(s),
            len(p.tip.x),
            len(p.tip.y),
            len(p.tip.z),
            dir(a.x),
            dir(a.y),
            dir(a.z),
            len(p.contact.x),
            len(p.contact.y),
            len(p.contact.z),
            dir(p.normal.x),
            dir(p.normal.y),
            dir(p.normal.z)
        )?;
    }
    Ok(())
}
