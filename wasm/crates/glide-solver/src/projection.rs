//! Orthogonal projection of a point onto a surface (paper eq. 7).
//! INTERIM: interface only; the curve issue fills it in.
