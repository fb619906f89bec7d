//! DDS Security (SROS2) for pgame's nodes, set up from the environment exactly as `rcl` and the
//! ROS 2 RMWs do, so a keystore made by `ros2 security create_keystore` / `create_enclave`
//! (or `launch_scripts/create_keystore.sh`) secures pgame's nodes and rclcpp/rclpy ones alike.
//!
//! - `ROS_SECURITY_ENABLE`: security is on only when it is exactly `true`.
//! - `ROS_SECURITY_STRATEGY`: `Enforce` (exactly) refuses to start when the enclave's files
//!   cannot be found; anything else is Permissive: the node starts unsecured with a WARN.
//! - The enclave: `ROS_SECURITY_ENCLAVE_OVERRIDE` if set and non-empty, else
//!   `--ros-args --enclave NAME`, else `/`; its files are in
//!   `$ROS_SECURITY_KEYSTORE/enclaves/<enclave>` (`/` is the `enclaves` folder itself).
//! - The files are those of `rmw_dds_common`: identity_ca.cert.pem, cert.pem, key.pem,
//!   permissions_ca.cert.pem, governance.p7s and permissions.p7s.
//!
//! As with the RMWs, the strategy only covers files that are not there: files that are
//! there but do not verify (a tampered permissions document, a certificate of another CA)
//! stop the node under either strategy, with an error naming the file.
//!
//! The participant gets RustDDS's builtin plugins (authentication, access control,
//! AES-GCM crypto) with the `security` cargo feature; without it, an enabled security is
//! refused under Enforce and ignored with a WARN under Permissive.

use std::path::{Path, PathBuf};

use ros2_client::dds::{Context, ContextOptions};

use super::error::NodeError;
pub use super::error::SecurityError;

/// The enclave's files, in the order they are checked (`rmw_dds_common`'s names).
pub const SECURITY_FILES: [&str; 6] = [
    "identity_ca.cert.pem",
    "cert.pem",
    "key.pem",
    "permissions_ca.cert.pem",
    "governance.p7s",
    "permissions.p7s",
];

/// The security environment variables (unset = `None`), read once so that the decision is
/// a pure function of them.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SecurityEnv {
    pub enable: Option<String>,
    pub strategy: Option<String>,
    pub keystore: Option<String>,
    pub enclave_override: Option<String>,
}

impl SecurityEnv {
    /// The process's `ROS_SECURITY_*` variables.
    pub fn from_process() -> SecurityEnv {
        let var = |name: &str| std::env::var(name).ok();
        SecurityEnv {
            enable: var("ROS_SECURITY_ENABLE"),
            strategy: var("ROS_SECURITY_STRATEGY"),
            keystore: var("ROS_SECURITY_KEYSTORE"),
            enclave_override: var("ROS_SECURITY_ENCLAVE_OVERRIDE"),
        }
    }

    fn strategy(&self) -> Strategy {
        if self.strategy.as_deref() == Some("Enforce") {
            Strategy::Enforce
        } else {
            Strategy::Permissive
        }
    }
}

/// `ROS_SECURITY_STRATEGY`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Strategy {
    Enforce,
    Permissive,
}

/// What the node does about security.
#[derive(Clone, Debug, PartialEq)]
pub enum SecurityPlan {
    /// `ROS_SECURITY_ENABLE` is not `true`.
    Off,
    /// Permissive and the enclave's files cannot be found: unsecured, with this warning.
    Unsecured { warning: String },
    /// Secured with the enclave's files in `dir`.
    Secure { enclave: String, dir: PathBuf },
}

/// Decides, as `rcl_get_security_options_from_environment` and the RMW do, whether and
/// with which files to secure the participant. `enclave_arg` is `--enclave`. Only looks at
/// which files exist; [`create_context`] checks what they hold.
pub fn plan(env: &SecurityEnv, enclave_arg: Option<&str>) -> Result<SecurityPlan, SecurityError> {
    if env.enable.as_deref() != Some("true") {
        return Ok(SecurityPlan::Off);
    }
    let strategy = env.strategy();
    let unsecured = |e: SecurityError| match strategy {
        Strategy::Enforce => Err(e),
        Strategy::Permissive => Ok(SecurityPlan::Unsecured {
            warning: format!("{e}; ROS_SECURITY_STRATEGY is not Enforce, so running unsecured"),
        }),
    };
    let enclave = match env.enclave_override.as_deref() {
        Some(o) if !o.is_empty() => o.to_string(),
        _ => enclave_arg.unwrap_or("/").to_string(),
    };
    let keystore = match env.keystore.as_deref() {
        Some(k) if !k.is_empty() => Path::new(k),
        _ => return unsecured(SecurityError::NoKeystore),
    };
    let dir = enclave_dir(keystore, &enclave);
    if !dir.is_dir() {
        return unsecured(SecurityError::NoEnclave(dir));
    }
    let missing: Vec<&str> = SECURITY_FILES
        .iter()
        .copied()
        .filter(|f| !dir.join(f).is_file())
        .collect();
    if !missing.is_empty() {
        return unsecured(SecurityError::MissingFiles {
            dir,
            missing: missing.join(", "),
        });
    }
    Ok(SecurityPlan::Secure { enclave, dir })
}

/// `<keystore>/enclaves/<enclave>`, the enclave's leading `/` dropped and its other `/`
/// as path separators (rcl's `exact_match_lookup`).
pub fn enclave_dir(keystore: &Path, enclave: &str) -> PathBuf {
    let mut dir = keystore.join("enclaves");
    let relative = enclave.strip_prefix('/').unwrap_or(enclave);
    for part in relative.split('/').filter(|p| !p.is_empty()) {
        dir.push(part);
    }
    dir
}

/// The ros2-client context (its DDS participant) for `domain`, secured as the environment
/// and `--enclave` say.
pub fn create_context(domain: u16, enclave_arg: Option<&str>) -> Result<Context, NodeError> {
    let options = ContextOptions::new().domain_id(domain);
    let env = SecurityEnv::from_process();
    let options = match plan(&env, enclave_arg)? {
        SecurityPlan::Off => options,
        SecurityPlan::Unsecured { warning } => {
            log::warn!(target: "pgame::security", "{warning}");
            options
        }
        SecurityPlan::Secure { enclave, dir } => match secured(options, &dir, env.strategy())? {
            Secured::Yes(options) => {
                log::info!(
                    target: "pgame::security",
                    "DDS Security on: enclave {enclave} ({})",
                    dir.display()
                );
                return Context::with_options(options).map_err(|e| {
                    SecurityError::Refused {
                        dir: dir.clone(),
                        reason: e.to_string(),
                    }
                    .into()
                });
            }
            Secured::No(options) => options,
        },
    };
    Context::with_options(options)
        .map_err(|e| NodeError::Dds(format!("cannot create DDS participant: {e}")))
}

/// The context options with security, or without it (this build has none; warned).
enum Secured {
    #[cfg_attr(not(feature = "security"), allow(dead_code))]
    Yes(ContextOptions),
    #[cfg_attr(feature = "security", allow(dead_code))]
    No(ContextOptions),
}

#[cfg(not(feature = "security"))]
fn secured(
    options: ContextOptions,
    _dir: &Path,
    strategy: Strategy,
) -> Result<Secured, SecurityError> {
    if strategy == Strategy::Enforce {
        return Err(SecurityError::NotBuilt);
    }
    log::warn!(
        target: "pgame::security",
        "ROS_SECURITY_ENABLE is true but this build has no DDS Security (build with \
         `--features security`); ROS_SECURITY_STRATEGY is not Enforce, so running unsecured"
    );
    Ok(Secured::No(options))
}

#[cfg(feature = "security")]
fn secured(
    options: ContextOptions,
    dir: &Path,
    _strategy: Strategy,
) -> Result<Secured, SecurityError> {
    // Files that are there but do not verify stop the node under either strategy (the RMWs
    // do the same).
    files::check(dir)?;
    // SROS2 keys are not encrypted (RustDDS cannot decrypt a key file either).
    Ok(Secured::Yes(options.enable_security(dir, String::new())))
}

/// What RustDDS will check when the participant is built, checked first file by file: its
/// own errors do not say which file failed ("Validating local permissions failed"), and
/// "which file" is what an operator needs. RustDDS still does the authoritative checks.
#[cfg(feature = "security")]
mod files {
    use std::path::Path;

    use openssl::pkcs7::{Pkcs7, Pkcs7Flags};
    use openssl::pkey::{PKey, Private};
    use openssl::stack::Stack;
    use openssl::x509::store::X509StoreBuilder;
    use openssl::x509::X509;

    use super::SecurityError;

    fn bad(dir: &Path, file: &str, reason: impl Into<String>) -> SecurityError {
        SecurityError::BadFile {
            file: dir.join(file),
            reason: reason.into(),
        }
    }

    fn read(dir: &Path, file: &str) -> Result<Vec<u8>, SecurityError> {
        std::fs::read(dir.join(file)).map_err(|e| bad(dir, file, format!("cannot read: {e}")))
    }

    fn certificate(dir: &Path, file: &str) -> Result<X509, SecurityError> {
        X509::from_pem(&read(dir, file)?)
            .map_err(|e| bad(dir, file, format!("not a PEM X.509 certificate: {e}")))
    }

    fn key(dir: &Path, file: &str) -> Result<PKey<Private>, SecurityError> {
        PKey::private_key_from_pem(&read(dir, file)?).map_err(|e| {
            bad(
                dir,
                file,
                format!("not an unencrypted PEM private key: {e}"),
            )
        })
    }

    /// A signed document (S/MIME) whose signer is exactly `ca`, as the DDS Security
    /// builtin access control requires of governance and permissions.
    fn signed_by(dir: &Path, file: &str, ca: &X509) -> Result<(), SecurityError> {
        let bytes = read(dir, file)?;
        let (pkcs7, content) = Pkcs7::from_smime(&bytes)
            .map_err(|e| bad(dir, file, format!("not an S/MIME signed document: {e}")))?;
        let mut signers = Stack::new().map_err(|e| bad(dir, file, e.to_string()))?;
        signers
            .push(ca.clone())
            .map_err(|e| bad(dir, file, e.to_string()))?;
        let store = X509StoreBuilder::new()
            .map_err(|e| bad(dir, file, e.to_string()))?
            .build();
        // NOINTERN: the signer must be the permissions CA itself, not a certificate the
        // document carries; NOVERIFY: so no chain is built (the CA is the trust anchor).
        pkcs7
            .verify(
                &signers,
                &store,
                content.as_deref(),
                None,
                Pkcs7Flags::NOINTERN | Pkcs7Flags::NOVERIFY,
            )
            .map_err(|e| {
                bad(
                    dir,
                    file,
                    format!(
                        "its signature does not verify against permissions_ca.cert.pem \
                         (tampered, or signed by another CA): {e}"
                    ),
                )
            })
    }

    pub(super) fn check(dir: &Path) -> Result<(), SecurityError> {
        let identity_ca = certificate(dir, "identity_ca.cert.pem")?;
        let cert = certificate(dir, "cert.pem")?;
        let ca_key = identity_ca
            .public_key()
            .map_err(|e| bad(dir, "identity_ca.cert.pem", e.to_string()))?;
        if !cert.verify(&ca_key).unwrap_or(false) {
            return Err(bad(
                dir,
                "cert.pem",
                "not signed by identity_ca.cert.pem (a certificate of another CA?)",
            ));
        }
        let now = openssl::asn1::Asn1Time::days_from_now(0)
            .map_err(|e| bad(dir, "cert.pem", e.to_string()))?;
        if cert.not_after() < now || cert.not_before() > now {
            return Err(bad(
                dir,
                "cert.pem",
                format!(
                    "not valid now (valid from {} to {})",
                    cert.not_before(),
                    cert.not_after()
                ),
            ));
        }
        let private = key(dir, "key.pem")?;
        let public = cert
            .public_key()
            .map_err(|e| bad(dir, "cert.pem", e.to_string()))?;
        if !public.public_eq(&private) {
            return Err(bad(dir, "key.pem", "not the private key of cert.pem"));
        }
        let permissions_ca = certificate(dir, "permissions_ca.cert.pem")?;
        signed_by(dir, "governance.p7s", &permissions_ca)?;
        signed_by(dir, "permissions.p7s", &permissions_ca)?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn env(enable: &str, strategy: &str, keystore: &Path) -> SecurityEnv {
        SecurityEnv {
            enable: Some(enable.into()),
            strategy: Some(strategy.into()),
            keystore: Some(keystore.to_string_lossy().into_owned()),
            enclave_override: None,
        }
    }

    /// A keystore with enclave `/a/b` holding every file (empty: `plan` only looks at
    /// names) and enclave `/half` holding only cert.pem.
    fn keystore() -> PathBuf {
        let root = std::env::temp_dir().join(format!(
            "pgame-sec-{}-{:?}",
            std::process::id(),
            std::thread::current().id()
        ));
        let full = root.join("enclaves/a/b");
        std::fs::create_dir_all(&full).unwrap();
        for f in SECURITY_FILES {
            std::fs::write(full.join(f), "").unwrap();
        }
        let half = root.join("enclaves/half");
        std::fs::create_dir_all(&half).unwrap();
        std::fs::write(half.join("cert.pem"), "").unwrap();
        root
    }

    #[test]
    fn security_is_on_only_for_exactly_true() {
        let ks = keystore();
        for v in ["True", "1", "yes", ""] {
            assert_eq!(
                plan(&env(v, "Enforce", &ks), Some("/a/b")),
                Ok(SecurityPlan::Off)
            );
        }
        assert_eq!(plan(&SecurityEnv::default(), None), Ok(SecurityPlan::Off));
        assert_eq!(
            plan(&env("true", "Enforce", &ks), Some("/a/b")),
            Ok(SecurityPlan::Secure {
                enclave: "/a/b".into(),
                dir: ks.join("enclaves/a/b")
            })
        );
    }

    #[test]
    fn the_override_wins_over_the_enclave_argument_and_slash_is_the_default() {
        let ks = keystore();
        let mut e = env("true", "Enforce", &ks);
        e.enclave_override = Some("/a/b".into());
        assert!(matches!(
            plan(&e, Some("/elsewhere")),
            Ok(SecurityPlan::Secure { ref enclave, .. }) if enclave == "/a/b"
        ));
        // An empty override is no override (rcl).
        e.enclave_override = Some(String::new());
        assert_eq!(
            plan(&e, Some("/elsewhere")),
            Err(SecurityError::NoEnclave(ks.join("enclaves/elsewhere")))
        );
        // No --enclave: "/", the enclaves folder itself, which holds no identity here.
        assert!(matches!(
            plan(&e, None),
            Err(SecurityError::MissingFiles { ref dir, .. }) if *dir == ks.join("enclaves")
        ));
    }

    #[test]
    fn enforce_refuses_what_permissive_runs_unsecured() {
        let ks = keystore();
        // (enclave, what the permissive warning names, is the Enforce error the expected one)
        type Case = (
            Option<&'static str>,
            &'static str,
            fn(&SecurityError) -> bool,
        );
        let cases: [Case; 3] = [
            (Some("/nowhere"), "/nowhere", |e| {
                matches!(e, SecurityError::NoEnclave(_))
            }),
            (Some("/half"), "key.pem", |e| {
                matches!(e, SecurityError::MissingFiles { missing, .. }
                    if missing == "identity_ca.cert.pem, key.pem, permissions_ca.cert.pem, governance.p7s, permissions.p7s")
            }),
            (Some("/a/b"), "", |_| false),
        ];
        for (enclave, says, is_expected) in cases {
            match plan(&env("true", "Enforce", &ks), enclave) {
                Err(e) => assert!(is_expected(&e), "{e}"),
                Ok(p) => assert!(matches!(p, SecurityPlan::Secure { .. })),
            }
            // Anything but exactly "Enforce" is permissive.
            for strategy in ["Permissive", "enforce", ""] {
                match plan(&env("true", strategy, &ks), enclave) {
                    Ok(SecurityPlan::Unsecured { warning }) => {
                        assert!(warning.contains(says), "{warning}")
                    }
                    Ok(SecurityPlan::Secure { .. }) => assert_eq!(enclave, Some("/a/b")),
                    other => panic!("{other:?}"),
                }
            }
        }
        let mut no_keystore = env("true", "Enforce", &ks);
        no_keystore.keystore = Some(String::new());
        assert_eq!(plan(&no_keystore, None), Err(SecurityError::NoKeystore));
    }

    #[test]
    fn enclave_names_map_to_folders_under_enclaves() {
        let ks = Path::new("/ks");
        assert_eq!(enclave_dir(ks, "/"), PathBuf::from("/ks/enclaves"));
        assert_eq!(
            enclave_dir(ks, "/pgame_planner"),
            PathBuf::from("/ks/enclaves/pgame_planner")
        );
        assert_eq!(enclave_dir(ks, "/a/b"), PathBuf::from("/ks/enclaves/a/b"));
    }
}
