#pragma once

// The files of one DDS Security identity folder, as `foid security` writes them and as
// `foidd --security` / `foid --security` read them. Every folder is self-contained (it holds
// copies of the CA certificate, the governance and the CRL), so it can be handed to its user
// alone.
namespace foid::transport::security_files {

inline constexpr const char* kIdentityCa = "identity_ca.pem";      // the CA that signs identities
inline constexpr const char* kCertificate = "identity.pem";        // this participant's certificate
inline constexpr const char* kPrivateKey = "identity_key.pem";     // its EC prime256v1 key
inline constexpr const char* kPermissionsCa = "permissions_ca.pem"; // the CA that signs the XML
inline constexpr const char* kGovernance = "governance.p7s";       // signed domain rules
inline constexpr const char* kPermissions = "permissions.p7s";     // signed grants of this identity
inline constexpr const char* kRevocations = "crl.pem";             // identities withdrawn so far

}  // namespace foid::transport::security_files
