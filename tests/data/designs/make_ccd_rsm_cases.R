# Generates ccd_rsm_cases.json: central composite designs of R 4.2.2 (Debian 12 r-base-core
# 4.2.2.20221110) and rsm 2.10.6 (Debian 12 does not package rsm: installed from the CRAN sources,
# cran/rsm commit d6a6dd1, with `R CMD INSTALL -l LIB rsm`, estimability from r-cran-estimability).
# rsm's alpha = "orthogonal" blocks the design orthogonally (the cube and the axial block, each with
# its centre points). Run from this folder:
#   R_LIBS=LIB Rscript make_ccd_rsm_cases.R > ccd_rsm_cases.json
suppressMessages(library(rsm))
num <- function(v) paste0("[", paste(sprintf("%.17g", v), collapse = ", "), "]")
rows <- function(m) paste0("[", paste(apply(m, 1, num), collapse = ", "), "]")
cases <- character()
add <- function(k, n0, alpha, inscribed = FALSE) {
  d <- ccd(k, n0 = n0, alpha = alpha, randomize = FALSE, inscribed = inscribed)
  x <- as.matrix(d[, attr(d, "rsdes")$primary])
  type <- if (inscribed) "inscribed" else "circumscribed"
  id <- sprintf("rsm_ccd_k%d_%s_%s_n0_%d_%d", k, alpha, type, n0[1], n0[2])
  call <- sprintf("ccd(%d, n0 = c(%d, %d), alpha = \\\"%s\\\", randomize = FALSE, inscribed = %s)", k, n0[1], n0[2],
                  alpha, if (inscribed) "TRUE" else "FALSE")
  cases <<- c(cases, sprintf(
    "{\"id\": \"%s\", \"call\": \"%s\", \"k\": %d, \"cube_centres\": %d, \"axial_centres\": %d, \"alpha\": \"%s\", \"type\": \"%s\", \"matrix\": %s}",
    id, call, k, n0[1], n0[2], alpha, type, rows(x)))
}
for (k in 2:4) for (n0 in list(c(4, 4), c(2, 1), c(0, 3))) add(k, n0, "orthogonal")
add(3, c(4, 4), "orthogonal", inscribed = TRUE)
for (k in 2:4) add(k, c(4, 4), "rotatable")
add(3, c(2, 2), "faces")
cat(sprintf("{\"about\": \"%s\",\n \"cases\": [\n  %s\n]}\n", paste(R.version.string, "; rsm", packageVersion("rsm")),
            paste(cases, collapse = ",\n  ")))
