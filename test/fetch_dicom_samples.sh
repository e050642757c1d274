#!/bin/sh
# fetch_dicom_samples.sh DIR — puts the two real RT-STRUCT samples the DICOM
# tests use into DIR (default ~/.cache/cmbg-samples), without installing
# anything: `apt-get download` of the Debian packages, then `dpkg -x` of the
# one file each. Idempotent (does nothing when both files are there); prints a
# message and exits 0 when impossible (offline, no apt), and the tests then
# skip. The samples are not committed (see fixtures/README.md for licences):
#   DIR/octave-dicom/rtstruct.dcm  from octave-dicom   .../packages/dicom-*/imdata/rtstruct.dcm
#   DIR/pydicom/rtstruct.dcm       from python3-pydicom .../pydicom/data/test_files/rtstruct.dcm
dir=${1:-${HOME:-/tmp}/.cache/cmbg-samples}
if [ -f "$dir/octave-dicom/rtstruct.dcm" ] && [ -f "$dir/pydicom/rtstruct.dcm" ]; then exit 0; fi
if ! command -v apt-get >/dev/null 2>&1 || ! command -v dpkg >/dev/null 2>&1; then
  echo "fetch_dicom_samples: apt-get/dpkg not available; DICOM sample tests will be skipped"; exit 0
fi
mkdir -p "$dir" || { echo "fetch_dicom_samples: cannot create $dir; sample tests skipped"; exit 0; }
tmp=$(mktemp -d "$dir/fetch.XXXXXX") || exit 0
trap 'rm -rf "$tmp"' EXIT
fetch() {  # fetch PACKAGE NAME FIND-PATTERN
  [ -f "$dir/$2/rtstruct.dcm" ] && return 0
  if ! (cd "$tmp" && apt-get download "$1" >/dev/null 2>&1); then
    echo "fetch_dicom_samples: 'apt-get download $1' failed (offline? try apt-get update); its tests will be skipped"
    return 0
  fi
  mkdir -p "$tmp/x-$2" && dpkg -x "$tmp"/"$1"_*.deb "$tmp/x-$2" || return 0
  f=$(find "$tmp/x-$2" -path "$3" -name rtstruct.dcm | head -n 1)
  if [ -z "$f" ]; then echo "fetch_dicom_samples: no rtstruct.dcm in $1"; return 0; fi
  mkdir -p "$dir/$2" && cp "$f" "$dir/$2/rtstruct.dcm.part" && mv "$dir/$2/rtstruct.dcm.part" "$dir/$2/rtstruct.dcm"
  echo "fetch_dicom_samples: $dir/$2/rtstruct.dcm (from $1)"
}
fetch octave-dicom octave-dicom '*/imdata/*'
fetch python3-pydicom pydicom '*/test_files/*'
exit 0
